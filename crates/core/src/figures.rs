//! The paper's figures as SVG, drawn with plotters: body angle Y over time (actual, stitched,
//! predicted, the fall threshold and the primitive boundaries; Fig. 2) and the
//! precision–recall curve over inertial multipliers (Fig. 3). Pure: data in, SVG text out.

use plotters::prelude::*;

/// Fig. 2 for one sequence. Angles are sampled at `sample_rate_hz` from time 0.
pub struct AngleFigure<'a> {
    /// The caption, e.g. the sequence's primitives.
    pub title: &'a str,
    /// Samples per second of every curve.
    pub sample_rate_hz: f64,
    /// The body angle Y measured when the sequence was executed, if it was.
    pub actual: Option<&'a [f64]>,
    /// The stitched trajectory (Algorithm 4).
    pub stitched: &'a [f64],
    /// The predicted trajectory (Algorithm 3).
    pub predicted: &'a [f64],
    /// `fallenThresh` (rad), drawn at ± this value.
    pub fallen_threshold: f64,
    /// Where each part of the sequence starts (s), labelled.
    pub boundaries: &'a [(f64, String)],
}

/// One point of Fig. 3.
pub struct PrPoint {
    /// The multiplier the point is labelled with.
    pub inertial_multiplier: f64,
    /// Its precision, the vertical axis.
    pub precision: f64,
    /// Its recall, the horizontal axis.
    pub recall: f64,
}

/// A figure, or plotters' error as text.
type Result<T> = std::result::Result<T, String>;

/// Any drawing error as text.
fn fail(e: impl std::fmt::Display) -> String {
    e.to_string()
}

/// Draws Fig. 2: the three curves (actual dash-dot black, stitched dashed blue, predicted red,
/// as in the paper), ±threshold as grey lines, boundaries as dotted verticals.
pub fn angle_figure(figure: &AngleFigure<'_>) -> Result<String> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (900, 420)).into_drawing_area();
        root.fill(&WHITE).map_err(fail)?;
        let time = |n: usize| n.saturating_sub(1) as f64 / figure.sample_rate_hz;
        let length = figure
            .stitched
            .len()
            .max(figure.actual.map_or(0, <[f64]>::len));
        let all = figure
            .stitched
            .iter()
            .chain(figure.predicted)
            .chain(figure.actual.into_iter().flatten());
        let peak = all
            .fold(figure.fallen_threshold, |m, v| m.max(v.abs()))
            .min(4.0 * figure.fallen_threshold)
            * 1.1;
        let mut chart = ChartBuilder::on(&root)
            .caption(figure.title, ("sans-serif", 18))
            .margin(12)
            .x_label_area_size(36)
            .y_label_area_size(52)
            .build_cartesian_2d(0.0..time(length).max(0.01), -peak..peak)
            .map_err(fail)?;
        chart
            .configure_mesh()
            .x_desc("time (s)")
            .y_desc("body angle Y (rad)")
            .draw()
            .map_err(fail)?;
        let points = |samples: &[f64]| -> Vec<(f64, f64)> {
            samples
                .iter()
                .enumerate()
                .map(|(i, &v)| (i as f64 / figure.sample_rate_hz, v.clamp(-peak, peak)))
                .collect()
        };
        for sign in [1.0, -1.0] {
            let y = sign * figure.fallen_threshold;
            chart
                .draw_series(LineSeries::new(
                    [(0.0, y), (time(length), y)],
                    BLACK.mix(0.3),
                ))
                .map_err(fail)?;
        }
        for (start, label) in figure.boundaries {
            chart
                .draw_series(LineSeries::new(
                    [(*start, -peak), (*start, peak)],
                    BLACK.mix(0.15),
                ))
                .map_err(fail)?
                .label(label.as_str());
        }
        if let Some(actual) = figure.actual {
            chart
                .draw_series(DashedLineSeries::new(
                    points(actual),
                    6,
                    3,
                    BLACK.stroke_width(2),
                ))
                .map_err(fail)?
                .label("actual")
                .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], BLACK));
        }
        chart
            .draw_series(DashedLineSeries::new(
                points(figure.stitched),
                8,
                4,
                BLUE.stroke_width(2),
            ))
            .map_err(fail)?
            .label("stitched")
            .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], BLUE));
        chart
            .draw_series(LineSeries::new(
                points(figure.predicted),
                RED.stroke_width(2),
            ))
            .map_err(fail)?
            .label("predicted")
            .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], RED));
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()
            .map_err(fail)?;
        root.present().map_err(fail)?;
    }
    Ok(svg)
}

/// Draws Fig. 3: precision against recall, each point labelled with its multiplier.
pub fn precision_recall_figure(title: &str, points: &[PrPoint]) -> Result<String> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (600, 480)).into_drawing_area();
        root.fill(&WHITE).map_err(fail)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 18))
            .margin(16)
            .x_label_area_size(36)
            .y_label_area_size(48)
            .build_cartesian_2d(0.0..1.05, 0.0..1.05)
            .map_err(fail)?;
        chart
            .configure_mesh()
            .x_desc("recall")
            .y_desc("precision")
            .draw()
            .map_err(fail)?;
        let xy: Vec<(f64, f64)> = points.iter().map(|p| (p.recall, p.precision)).collect();
        chart
            .draw_series(LineSeries::new(xy.clone(), BLUE.stroke_width(2)))
            .map_err(fail)?;
        chart
            .draw_series(xy.iter().map(|&p| Circle::new(p, 4, BLUE.filled())))
            .map_err(fail)?;
        chart
            .draw_series(points.iter().map(|p| {
                Text::new(
                    format!("{}", p.inertial_multiplier),
                    (p.recall, p.precision),
                    ("sans-serif", 13),
                )
            }))
            .map_err(fail)?;
        root.present().map_err(fail)?;
    }
    Ok(svg)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The texts of a well-formed SVG document, and how many polylines it draws.
    fn parse(svg: &str) -> (Vec<String>, usize) {
        let document = roxmltree::Document::parse(svg).expect("the SVG is well-formed XML");
        assert_eq!(document.root_element().tag_name().name(), "svg");
        let texts = document
            .descendants()
            .filter(|n| n.has_tag_name("text"))
            .filter_map(|n| n.text().map(|t| t.trim().to_string()))
            .collect();
        let polylines = document
            .descendants()
            .filter(|n| n.has_tag_name("polyline"))
            .count();
        (texts, polylines)
    }

    #[test]
    fn the_angle_figure_draws_its_curves() {
        let stitched = [0.0, 0.1, 0.2, 0.3];
        let predicted = [0.0, 0.1, 0.3, 1.2];
        let figure = |actual| AngleFigure {
            title: "A, B",
            sample_rate_hz: 100.0,
            actual,
            stitched: &stitched,
            predicted: &predicted,
            fallen_threshold: 1.0,
            boundaries: &[],
        };
        let (texts, with_actual) =
            parse(&angle_figure(&figure(Some(&[0.0, 0.1, 0.25, 1.1]))).unwrap());
        for label in ["actual", "stitched", "predicted", "A, B"] {
            assert!(texts.iter().any(|t| t == label), "{label} in {texts:?}");
        }
        let (texts, without_actual) = parse(&angle_figure(&figure(None)).unwrap());
        assert!(!texts.iter().any(|t| t == "actual"));
        assert!(
            with_actual > without_actual,
            "the actual curve is drawn only when there is one"
        );
    }

    #[test]
    fn the_pr_figure_labels_every_point() {
        let points: Vec<PrPoint> = [(60.0, 1.0, 0.4), (90.0, 0.72, 1.0)]
            .map(|(m, p, r)| PrPoint {
                inertial_multiplier: m,
                precision: p,
                recall: r,
            })
            .into();
        let (texts, _) = parse(&precision_recall_figure("PR", &points).unwrap());
        assert!(
            texts.iter().any(|t| t == "60") && texts.iter().any(|t| t == "90"),
            "{texts:?}"
        );
    }
}
