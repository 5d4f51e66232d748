//! What Feasibility reads: the recorded traces of one axis. A module of its own so that the
//! linear path ([`predict`](super::predict)) and the tabulated one
//! ([`tabulated`](super::tabulated)) both read it without depending on each other both ways.

/// Recorded (already processed) traces of one axis, addressed by primitive index.
pub trait TraceSource {
    /// `single_P`: executed from the initial pose.
    fn single(&self, primitive: usize) -> &[f64];
    /// `startSingle_P`: executed from the primitive's own first keyframe.
    fn start_single(&self, primitive: usize) -> &[f64];
    /// `interpolation_{from,to}`: from the last keyframe of `from` to the first of `to`.
    fn interpolation(&self, from: usize, to: usize) -> &[f64];
}
