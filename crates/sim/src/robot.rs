//! The NAO as a rapier3d world: a floating multibody rooted at the torso on a flat floor, with
//! position servos, and the inertial unit's body angles.

use super::model::{self, LinkSpec, SERVOS, SOLE_BELOW_ANKLE, Shape, TORSO_LINK};
use super::motion::{JointAngles, joint_index};
use super::{Settings, SimError};
use profeasm_core::domain::Model;
use profeasm_core::nao::{self, COUPLED_HIP_YAW_PITCH};
use rapier3d::glamx::{Mat3, Quat, Vec3};
use rapier3d::prelude::*;

/// Servo gains (ForceBased PD: τ = kp·(q* − q) + kd·(q̇* − q̇), capped at the joint's torque
/// limit). NAO's motor-board gains are not published; these are ours, chosen so the legs hold
/// StandInit within a few milliradians and the arms track 0.7 × their maximum speed with
/// little lag (docs/nao-model.md §Servos: a probe model stood with kp 30–10 000 and kd 0.5–50).
pub(crate) const LEG_GAINS: (f64, f64) = (100.0, 2.0);
/// Head and arm joints move light links; lower gains keep them well damped.
pub(crate) const ARM_GAINS: (f64, f64) = (40.0, 0.6);
/// Viscous damping on every joint (N·m·s/rad): rapier's default for multibody joints, kept
/// explicit. The free root joint gets none, so the falling robot meets no air drag.
const JOINT_DAMPING: f32 = 0.1;
/// Reflected rotor inertia (armature, kg·m²) of the leg motors (motor type 1, reductions 201.3
/// and 130.85) and of the head and arm motors (type 3, 150.27 and 173.22), added to each
/// joint's generalized inertia. NAO's rotor inertias are not published; these are our
/// estimates of J_rotor·N² for ~2–5·10⁻⁷ kg·m² rotors (docs/nao-model.md §Servos). Besides
/// being physical they make the light links less sensitive to the step size.
pub(crate) const LEG_ARMATURE: f32 = 0.02;
/// Armature of each head and arm motor (kg·m²); see [`LEG_ARMATURE`].
pub(crate) const ARM_ARMATURE: f32 = 0.005;
/// Natural frequency (Hz) of the floor contacts. rapier's default, 60 Hz, let a toe sink 6 mm
/// into the floor when the robot rocks onto it; 200 Hz keeps it under 2 mm (docs/nao-model.md
/// §Contacts).
const STATIC_CONTACT_HZ: f32 = 200.0;
/// Friction coefficient of the floor and of every robot collider before perturbation, between
/// the 0.5 of the ROS Gazebo NAO model and the 1.0 of our first rapier probe (docs/nao-model.md
/// §Contacts).
pub(crate) const FRICTION: f64 = 0.8;

/// One simulated joint with its servo.
#[derive(Debug, Clone, Copy)]
struct Actuator {
    /// Index in [`nao::JOINTS`] of the commanded value it follows.
    command: usize,
    /// Multibody link id of the body it moves.
    link: usize,
    /// The servo's kp and kd.
    gains: (f32, f32),
}

/// The robot on its floor, ready to step (docs/nao-model.md §Rapier).
pub(crate) struct World {
    /// The rapier world: floor, robot bodies and colliders, its multibody.
    pub world: PhysicsWorld,
    /// The torso, the multibody's root, whose rotation gives the body angles.
    pub torso: RigidBodyHandle,
    /// The left and right foot (the `l_ankle` and `r_ankle` links).
    pub feet: [RigidBodyHandle; 2],
    /// Any joint handle of the robot, to reach its multibody.
    handle: MultibodyJointHandle,
    /// One per simulated joint.
    actuators: Vec<Actuator>,
    /// The four bottom corners of each sole box in its foot's frame (left, right).
    foot_corners: [[Vec3; 4]; 2],
    /// Each body with its mass and centre of mass in its own frame, for the static balance
    /// (rapier fills in the bodies' mass properties only at the first step).
    masses: Vec<(RigidBodyHandle, f32, Vec3)>,
}

/// Per-run changes to the nominal robot (see [`super::Perturbation`]).
#[derive(Debug, Clone)]
pub(crate) struct Variation {
    /// Factor on kp and kd of each commanded joint, by [`nao::JOINTS`] index.
    pub gain_scale: JointAngles,
    /// Factor on the friction coefficient.
    pub friction_scale: f64,
    /// How far each sole's toe edge moves forward (m; negative: back).
    pub toe_offset_m: f64,
    /// Factor on the joint damping.
    pub damping_scale: f64,
}

impl Variation {
    /// The nominal robot.
    pub(crate) const NOMINAL: Variation = Variation {
        gain_scale: [1.0; super::motion::N],
        friction_scale: 1.0,
        toe_offset_m: 0.0,
        damping_scale: 1.0,
    };

    /// A link's collision shapes with this variation's sole: the foot's box lengthened or
    /// shortened at the toe, its heel where it was.
    fn shapes(&self, link: &LinkSpec) -> Vec<Shape> {
        link.shapes
            .iter()
            .map(|shape| match *shape {
                Shape::Cuboid {
                    mut half,
                    mut center,
                } if link.name == model::LEFT_FOOT || link.name == model::RIGHT_FOOT => {
                    half[0] += 0.5 * self.toe_offset_m;
                    center[0] += 0.5 * self.toe_offset_m;
                    Shape::Cuboid { half, center }
                }
                other => other,
            })
            .collect()
    }
}

/// A model vector as rapier's single-precision one.
fn v3(v: [f64; 3]) -> Vec3 {
    Vec3::new(v[0] as f32, v[1] as f32, v[2] as f32)
}

/// Whether a joint is a leg joint (hip, knee or ankle), which gets the leg gains and armature.
fn is_leg(name: &str) -> bool {
    ["Hip", "Knee", "Ankle"].iter().any(|p| name.contains(p))
}

/// A rapier collider for a model shape, placed in its link's frame.
fn collider(shape: &Shape) -> ColliderBuilder {
    match *shape {
        Shape::Cuboid { half, center } => {
            ColliderBuilder::cuboid(half[0] as f32, half[1] as f32, half[2] as f32)
                .translation(v3(center))
        }
        Shape::Capsule { a, b, radius } => {
            ColliderBuilder::capsule_from_endpoints(v3(a), v3(b), radius as f32)
        }
        Shape::Ball { center, radius } => {
            ColliderBuilder::ball(radius as f32).translation(v3(center))
        }
    }
}

/// The symmetric inertia tensor of (ixx, iyy, izz, ixy, ixz, iyz).
fn inertia_matrix(i: [f64; 6]) -> Mat3 {
    let [ixx, iyy, izz, ixy, ixz, iyz] = i.map(|v| v as f32);
    Mat3::from_cols(
        Vec3::new(ixx, ixy, ixz),
        Vec3::new(ixy, iyy, iyz),
        Vec3::new(ixz, iyz, izz),
    )
}

impl World {
    /// Builds the robot of `model` at its q = 0 places above the floor, servo gains and friction
    /// scaled by `variation`; [`World::place`] then poses it.
    pub(crate) fn new(
        model: Model,
        settings: &Settings,
        variation: &Variation,
    ) -> Result<World, SimError> {
        let links = model::links(model).ok_or(SimError::UnsupportedModel(model))?;
        let mut world = PhysicsWorld::new();
        world.gravity = Vec3::new(0.0, 0.0, -9.81);
        configure_solver(&mut world.integration_parameters, settings);

        let mu = (FRICTION * variation.friction_scale) as f32;
        let robot_groups =
            InteractionGroups::new(Group::GROUP_1, Group::GROUP_2, InteractionTestMode::And);
        let floor_groups =
            InteractionGroups::new(Group::GROUP_2, Group::GROUP_1, InteractionTestMode::And);
        let floor = world.insert_body(RigidBodyBuilder::fixed());
        world.insert_collider(
            ColliderBuilder::new(SharedShape::halfspace(Vec3::Z))
                .friction(mu)
                .collision_groups(floor_groups),
            Some(floor),
        );

        // Bodies at their q = 0 places: every link frame is parallel to the torso's.
        let mut origins: Vec<Vec3> = Vec::with_capacity(links.len());
        let mut bodies = Vec::with_capacity(links.len());
        let mut masses = Vec::with_capacity(links.len());
        for link in &links {
            let at = link.parent.map_or(Vec3::ZERO, |p| origins[p]) + v3(link.origin);
            origins.push(at);
            let mprops = MassProperties::with_inertia_matrix(
                v3(link.inertial.com),
                link.inertial.mass as f32,
                inertia_matrix(link.inertial.inertia),
            );
            let body = world.insert_body(
                RigidBodyBuilder::dynamic()
                    .translation(at)
                    .can_sleep(false)
                    .additional_mass_properties(mprops),
            );
            for shape in &variation.shapes(link) {
                world.insert_collider(
                    collider(shape)
                        .density(0.0)
                        .friction(mu)
                        .restitution(0.0)
                        .collision_groups(robot_groups),
                    Some(body),
                );
            }
            bodies.push(body);
            masses.push((body, link.inertial.mass as f32, v3(link.inertial.com)));
        }

        let mut handles = Vec::with_capacity(links.len());
        for (i, link) in links.iter().enumerate().skip(1) {
            let parent = bodies[link.parent.expect("only the torso has no parent")];
            let joint = Self::joint(model, link, variation)?;
            let handle = world
                .multibody_joints
                .insert(parent, bodies[i], joint, true)
                .ok_or_else(|| SimError::Model(format!("cannot attach {}", link.name)))?;
            handles.push((i, handle));
        }
        let handle = handles[0].1;

        let mut actuators = Vec::new();
        for &(i, h) in &handles {
            let link = &links[i];
            let command = joint_index(model, link.joint)
                .ok_or_else(|| SimError::Model(format!("no joint {}", link.joint)))?;
            let (_, link_id) = world.multibody_joints.get(h).expect("inserted");
            actuators.push(Actuator {
                command,
                link: link_id,
                gains: gains(link.joint, variation.gain_scale[command]),
            });
        }

        let (mb, _) = world.multibody_joints.get_mut(handle).expect("inserted");
        mb.set_self_contacts_enabled(false);
        // The free root's 6 DoFs come first; only the joints get damping.
        let damping = mb.damping_mut();
        for k in 0..damping.len() {
            damping[k] = if k < 6 {
                0.0
            } else {
                JOINT_DAMPING * variation.damping_scale as f32
            };
        }
        // Reflected rotor inertia (the shared HipYawPitch motor's split over its two joints).
        let rotors: Vec<(usize, f32)> = actuators
            .iter()
            .map(|a| {
                let dof = mb.link(a.link).expect("link").assembly_id();
                let leg = is_leg(nao::JOINTS[a.command].name);
                let armature = if leg { LEG_ARMATURE } else { ARM_ARMATURE };
                (dof, armature * share(nao::JOINTS[a.command].name) as f32)
            })
            .collect();
        let armature = mb.armature_mut();
        for (dof, value) in rotors {
            armature[dof] = value;
        }
        let coupled: Vec<usize> = [COUPLED_HIP_YAW_PITCH.0, COUPLED_HIP_YAW_PITCH.1]
            .iter()
            .map(|name| {
                let command = joint_index(model, name).expect("both models have HipYawPitch");
                actuators
                    .iter()
                    .find(|a| a.command == command)
                    .expect("HipYawPitch is simulated")
                    .link
            })
            .collect();
        // q(RHipYawPitch) = q(LHipYawPitch): one motor drives both (docs/nao-model.md
        // §Hip yaw-pitch).
        mb.add_dof_coupling(MultibodyDofCoupling {
            link1: coupled[0],
            dof1: 0,
            axis1: 3,
            link2: coupled[1],
            dof2: 0,
            axis2: 3,
            coeff: 1.0,
            offset: 0.0,
        });

        let foot_box = |name: &str| -> Result<[Vec3; 4], SimError> {
            let link = links
                .iter()
                .find(|l| l.name == name)
                .ok_or_else(|| SimError::Model(format!("no link {name}")))?;
            match variation.shapes(link).first() {
                Some(Shape::Cuboid { half, center }) => {
                    let (c, h) = (v3(*center), v3(*half));
                    Ok([(-1.0, -1.0), (-1.0, 1.0), (1.0, -1.0), (1.0, 1.0)]
                        .map(|(sx, sy)| c + Vec3::new(sx * h.x, sy * h.y, -h.z)))
                }
                _ => Err(SimError::Model(format!("{name} has no sole box"))),
            }
        };
        let foot_corners = [foot_box(model::LEFT_FOOT)?, foot_box(model::RIGHT_FOOT)?];
        let foot_body =
            |name: &str| bodies[links.iter().position(|l| l.name == name).expect("foot")];
        debug_assert!(
            foot_corners[0]
                .iter()
                .all(|c| { (c.z + SOLE_BELOW_ANKLE as f32).abs() < 1e-6 })
        );
        Ok(World {
            torso: bodies[TORSO_LINK],
            feet: [foot_body(model::LEFT_FOOT), foot_body(model::RIGHT_FOOT)],
            world,
            handle,
            actuators,
            foot_corners,
            masses,
        })
    }

    /// The revolute joint that moves `link`, with its limits and servo.
    fn joint(
        model: Model,
        link: &LinkSpec,
        variation: &Variation,
    ) -> Result<GenericJoint, SimError> {
        let limits = nao::find_joint(model, link.joint)
            .ok_or_else(|| SimError::Model(format!("no joint {}", link.joint)))?;
        let command = joint_index(model, link.joint).expect("found above");
        let (kp, kd) = gains(link.joint, variation.gain_scale[command]);
        let effort = SERVOS[command].effort * share(link.joint);
        // The physics enforces the position limits too (targets are clamped to them anyway).
        let builder = RevoluteJointBuilder::new(v3(link.axis).normalize())
            .local_anchor1(v3(link.origin))
            .local_anchor2(Vec3::ZERO)
            .contacts_enabled(false)
            .limits([limits.lower as f32, limits.upper as f32])
            .motor_model(MotorModel::ForceBased)
            .motor(0.0, 0.0, kp, kd)
            .motor_max_force(effort as f32);
        Ok(builder.build().into())
    }

    /// Puts the robot in `pose` at rest, the lower foot's sole flat on the floor and facing +X.
    pub(crate) fn place(&mut self, pose: &JointAngles) {
        let world = &mut self.world;
        let (mb, _) = world.multibody_joints.get_mut(self.handle).expect("robot");
        for a in &self.actuators {
            let joint = &mut mb.link_mut(a.link).expect("link").joint;
            let now = joint.coords()[3];
            joint.apply_displacement(&[pose[a.command] as f32 - now]);
        }
        mb.generalized_velocity_mut().fill(0.0);
        world.bodies[self.torso].set_position(Pose3::IDENTITY, true);
        mb.forward_kinematics(&world.bodies, true);
        mb.update_rigid_bodies(&mut world.bodies, false);

        // Try each foot as the support: rotate the robot so that sole is flat, and keep the
        // choice that leaves the other foot highest above the floor.
        let feet: Vec<Pose3> = self
            .feet
            .iter()
            .map(|f| *world.bodies[*f].position())
            .collect();
        let corners_z = |root: &Pose3| -> [f32; 2] {
            let mut low = [f32::MAX; 2];
            for (k, foot) in feet.iter().enumerate() {
                for c in &self.foot_corners[k] {
                    low[k] = low[k].min((*root * *foot * *c).z);
                }
            }
            low
        };
        let mut best: Option<(f32, Pose3)> = None;
        for (k, foot) in feet.iter().enumerate() {
            let root = Pose3::from_rotation(foot.rotation.inverse());
            let low = corners_z(&root);
            let clearance = low[1 - k] - low[k];
            if best.as_ref().is_none_or(|(c, _)| clearance > *c + 1e-6) {
                let lift = -low[0].min(low[1]);
                best = Some((clearance, Pose3::from_translation(Vec3::Z * lift) * root));
            }
        }
        let root = best.expect("two feet").1;
        let (mb, _) = world.multibody_joints.get_mut(self.handle).expect("robot");
        world.bodies[self.torso].set_position(root, true);
        mb.forward_kinematics(&world.bodies, true);
        mb.update_rigid_bodies(&mut world.bodies, false);
        for (_, body) in world.bodies.iter_mut() {
            body.set_linvel(Vec3::ZERO, true);
            body.set_angvel(Vec3::ZERO, true);
        }
    }

    /// Sets every servo's target angle and velocity.
    pub(crate) fn command(&mut self, pos: &JointAngles, vel: &JointAngles) {
        let (mb, _) = self
            .world
            .multibody_joints
            .get_mut(self.handle)
            .expect("robot");
        for a in &self.actuators {
            let (kp, kd) = a.gains;
            mb.link_mut(a.link).expect("link").joint.data.set_motor(
                JointAxis::AngX,
                pos[a.command] as f32,
                vel[a.command] as f32,
                kp,
                kd,
            );
        }
    }

    /// Advances the world by one physics step (`1 / step_hz`).
    pub(crate) fn step(&mut self) {
        self.world.step();
    }

    /// For the energy tests: servos off, gravity off, the robot a metre above the floor with
    /// every joint turning at `speed` rad/s towards the middle of its range.
    #[cfg(test)]
    pub(crate) fn set_free_flight(&mut self, speed: f32) {
        self.world.gravity = Vec3::ZERO;
        let (mb, _) = self
            .world
            .multibody_joints
            .get_mut(self.handle)
            .expect("robot");
        let mut velocities = vec![0.0; mb.ndofs()];
        for a in &self.actuators {
            let link = mb.link_mut(a.link).expect("link");
            // Zero gains would make the motor a rigid velocity lock: take its torque away.
            link.joint.data.set_motor_max_force(JointAxis::AngX, 0.0);
            let joint = &nao::JOINTS[a.command];
            let middle = 0.5 * (joint.lower + joint.upper) as f32;
            let dof = link.assembly_id();
            velocities[dof] = speed * (middle - link.joint.coords()[3]).signum();
        }
        mb.generalized_velocity_mut().copy_from_slice(&velocities);
        let lifted = *self.world.bodies[self.torso].position() * Pose3::from_translation(Vec3::Z);
        self.world.bodies[self.torso].set_position(lifted, true);
        mb.forward_kinematics(&self.world.bodies, true);
        mb.update_rigid_bodies(&mut self.world.bodies, false);
    }

    /// For the energy tests: (kinetic energy of the bodies and of the rotors, power the joint
    /// damping dissipates), J and W.
    #[cfg(test)]
    pub(crate) fn energy(&self) -> (f64, f64) {
        let (mb, _) = self.world.multibody_joints.get(self.handle).expect("robot");
        let v = mb.generalized_velocity();
        let mut rotors = 0.0;
        let mut damping = 0.0;
        for k in 6..v.len() {
            rotors += 0.5 * (mb.armature()[k] * v[k] * v[k]) as f64;
            damping += (mb.damping()[k] * v[k] * v[k]) as f64;
        }
        let bodies: f64 = self
            .world
            .bodies
            .iter()
            .map(|(_, b)| b.kinetic_energy() as f64)
            .sum();
        (bodies + rotors, damping)
    }

    #[cfg(test)]
    /// The angle of every simulated joint, by [`nao::JOINTS`] index (others left at 0).
    pub(crate) fn joint_angles(&self) -> JointAngles {
        let (mb, _) = self.world.multibody_joints.get(self.handle).expect("robot");
        let mut out = [0.0; super::motion::N];
        for a in &self.actuators {
            out[a.command] = mb.link(a.link).expect("link").joint().coords()[3] as f64;
        }
        out
    }

    /// Body angles as NAO's inertial unit reports them (docs/nao-model.md §Inertial unit):
    /// AngleX = atan2(R21, R22), AngleY = atan2(−R20, √(R21² + R22²)) with R the torso's
    /// rotation (world ← torso).
    /// AngleY > 0 leaning forward, AngleX > 0 leaning to the robot's right.
    pub(crate) fn body_angles(&self) -> (f64, f64) {
        body_angles(*self.world.bodies[self.torso].rotation())
    }

    /// The torso's angular speed (rad/s, world frame) and whether every generalized velocity
    /// and body pose is finite: what [`super::check_state`] judges divergence by. The speed
    /// is the free root joint's (its angular part follows the linear one), as the solver left
    /// it after the step.
    pub(crate) fn motion_state(&self) -> (f64, bool) {
        let (mb, _) = self.world.multibody_joints.get(self.handle).expect("robot");
        let v = mb.generalized_velocity();
        let poses_finite = self.world.bodies.iter().all(|(_, body)| {
            let pose = body.position();
            pose.translation.is_finite() && pose.rotation.is_finite()
        });
        let finite = poses_finite && v.iter().all(|x| x.is_finite());
        let spin = Vec3::new(v[3], v[4], v[5]).length();
        (spin as f64, finite)
    }

    /// For the divergence tests: the torso set spinning at `angvel` (rad/s, world frame).
    #[cfg(test)]
    pub(crate) fn spin_torso(&mut self, angvel: Vec3) {
        let (mb, _) = self
            .world
            .multibody_joints
            .get_mut(self.handle)
            .expect("robot");
        mb.generalized_velocity_mut().as_mut_slice()[3..6].copy_from_slice(&angvel.to_array());
    }

    /// How far the centre of mass lies behind the front edge and ahead of the back edge of
    /// the soles on the floor (m), along the robot's forward axis (+X after [`World::place`]).
    pub(crate) fn support_margins(&self) -> (f64, f64) {
        let bodies = &self.world.bodies;
        let (mass, moment) = self
            .masses
            .iter()
            .fold((0.0, 0.0), |(m, mx), (body, mass, com)| {
                let at = *bodies[*body].position() * *com;
                (m + *mass as f64, mx + (*mass * at.x) as f64)
            });
        let com_x = moment / mass;
        let corners: Vec<Vec3> = (0..2)
            .flat_map(|k| {
                let pose = *bodies[self.feet[k]].position();
                self.foot_corners[k].map(|c| pose * c)
            })
            .collect();
        // A sole whose corners are within a millimetre of the lowest one is on the floor.
        let floor = corners.iter().map(|c| c.z).fold(f32::MAX, f32::min);
        let touching = corners.iter().filter(|c| c.z < floor + 1e-3);
        let (heel, toe) = touching.fold((f32::MAX, f32::MIN), |(lo, hi), c| {
            (lo.min(c.x), hi.max(c.x))
        });
        (toe as f64 - com_x, com_x - heel as f64)
    }

    /// Where each foot's sole centre is in the world (for tests).
    #[cfg(test)]
    pub(crate) fn sole_positions(&self) -> [Vec3; 2] {
        [0, 1].map(|k| {
            let pose = self.world.bodies[self.feet[k]].position();
            let c = self.foot_corners[k];
            *pose * ((c[0] + c[3]) * 0.5)
        })
    }
}

/// The solver parameters every world of the simulator uses (docs/nao-model.md §Rapier).
pub(crate) fn configure_solver(p: &mut IntegrationParameters, settings: &Settings) {
    p.dt = (1.0 / settings.step_hz) as f32;
    p.num_solver_iterations = settings.solver_iterations.max(1);
    // Friction stays out of the position-correction (bias) pass: there it resisted the
    // correction's own velocities and, at 100 Hz, drained the energy of a robot rocking on its
    // toes, so it swung back where finer steps tip over. Two PGS iterations per substep stop the
    // soles creeping that friction in the bias pass used to stop.
    p.friction_in_bias_pass = false;
    p.num_internal_pgs_iterations = 2;
    p.static_contact_softness.natural_frequency = STATIC_CONTACT_HZ;
}

/// (AngleX, AngleY) of a torso rotation `q` (world ← torso); see [`World::body_angles`].
pub(crate) fn body_angles(q: Quat) -> (f64, f64) {
    let x = q * Vec3::X;
    let y = q * Vec3::Y;
    let z = q * Vec3::Z;
    let (r20, r21, r22) = (x.z as f64, y.z as f64, z.z as f64);
    let angle_x = r21.atan2(r22);
    let angle_y = (-r20).atan2((r21 * r21 + r22 * r22).sqrt());
    (angle_x, angle_y)
}

/// The share of a motor a joint carries: the one HipYawPitch motor drives both hips, so each
/// joint gets half its gains, torque and rotor inertia, and the coupling keeps them together.
fn share(joint: &str) -> f64 {
    if joint == COUPLED_HIP_YAW_PITCH.0 || joint == COUPLED_HIP_YAW_PITCH.1 {
        0.5
    } else {
        1.0
    }
}

/// A joint's (kp, kd): leg or arm gains, times `scale` and its [`share`] of the motor.
fn gains(joint: &str, scale: f64) -> (f32, f32) {
    let (kp, kd) = if is_leg(joint) { LEG_GAINS } else { ARM_GAINS };
    let s = scale * share(joint);
    ((kp * s) as f32, (kd * s) as f32)
}
