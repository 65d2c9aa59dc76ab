//! The rows part of a workspace: what the evaluation of the equations
//! writes (bodies' kinematics, residuals, Jacobian blocks, right-hand sides
//! and row scales), which rows are active or found dependent, and the
//! multipliers solved for them. Sized once for the model; only slices are
//! handed out, so that no step can grow or allocate them.

use crate::joint::constraint::{Jac, Unit};
use crate::kinematics::{BodyKin, MarkerKin};
use crate::math::Mat3;
use crate::model::Model;

/// Every equation's rows and right-hand sides, and the multipliers.
#[derive(Debug)]
pub(crate) struct Rows {
    kin: Vec<BodyKin<f64>>,
    /// Whether `kin` is still that of the state of the last successful
    /// inverse-dynamics solve (which evaluated it there), so that outputs
    /// read from the solution need not compute it again.
    kin_of_solve: bool,
    /// Every block's marker frames at the last evaluation (in the order of
    /// `Model::block_markers`), and the configuration fingerprint they and
    /// `kin`'s orientations belong to (`None` once `kin` is written
    /// elsewhere): the acceleration right-hand sides, evaluated at the
    /// same poses with new velocities, only update their velocities.
    frames: Vec<MarkerKin<f64>>,
    frames_of: Option<u64>,
    /// Residuals, velocity and acceleration right-hand sides, per equation.
    phi: Vec<f64>,
    vel_rhs: Vec<f64>,
    gamma: Vec<f64>,
    /// Jacobian blocks, block by block (`rows x bodies`, row-major).
    jac: Vec<Jac<f64>>,
    /// The constraints' memory at the last position-level evaluation.
    memory_next: Vec<f64>,
    /// Whether each equation's residual is a length (else an angle).
    is_length: Vec<bool>,
    /// The weights of length and angle residuals: one over their tolerances,
    /// so that a weighted residual at most 1 has converged.
    residual_weights: (f64, f64),
    row_scale: Vec<f64>,
    /// Velocity right-hand sides, scaled, at the factorised configuration.
    vel_rhs_scaled: Vec<f64>,
    /// Largest weighted residual of the last full evaluation, and its row.
    max_residual: (f64, usize),
    row_active: Vec<bool>,
    /// Equations found dependent by the last rank test (global rows).
    dependent: Vec<usize>,
    /// Per dependent equation, the multiplier direction that changes no
    /// generalised force (m values each): empty, or of the current
    /// dependent equations (cleared whenever they change).
    null_vectors: Vec<f64>,
    lambda: Vec<f64>,
    inv_inertia: Vec<Mat3>,
}

/// The rows' buffers borrowed side by side, for the evaluation that writes
/// them all at once.
pub(crate) struct RowsMut<'a> {
    pub kin: &'a [BodyKin<f64>],
    pub frames: &'a mut [MarkerKin<f64>],
    pub frames_of: &'a mut Option<u64>,
    pub phi: &'a mut [f64],
    pub vel_rhs: &'a mut [f64],
    pub gamma: &'a mut [f64],
    pub jac: &'a mut [Jac<f64>],
    pub memory_next: &'a mut [f64],
    pub max_residual: &'a mut (f64, usize),
    pub row_scale: &'a mut [f64],
    pub vel_rhs_scaled: &'a mut [f64],
    pub residual_weights: (f64, f64),
    pub is_length: &'a [bool],
    pub row_active: &'a [bool],
    pub inv_inertia: &'a [Mat3],
}

macro_rules! slices {
    ($($(#[$doc:meta])* $name:ident: $t:ty;)*) => {$(
        $(#[$doc])*
        #[inline]
        pub(crate) fn $name(&self) -> &[$t] {
            &self.$name
        }
    )*};
}

impl Rows {
    /// All rows of `model`, every equation active, residuals weighted by
    /// the model's length scale until an assembly sets its tolerances.
    pub(crate) fn new(model: &Model) -> Rows {
        let nb = model.bodies().len();
        let m = model.equation_count();
        let mut is_length = vec![false; m];
        for block in model.constraint_blocks() {
            for (k, e) in block.constraint.equations().iter().enumerate() {
                is_length[block.first_row + k] = e.unit == Unit::Length;
            }
        }
        Rows {
            kin: vec![BodyKin::GROUND; nb],
            kin_of_solve: false,
            frames: vec![MarkerKin::ground_origin(); model.block_markers.len()],
            frames_of: None,
            phi: vec![0.0; m],
            vel_rhs: vec![0.0; m],
            gamma: vec![0.0; m],
            jac: vec![Jac::default(); model.jac_len],
            memory_next: vec![0.0; model.memory_len],
            is_length,
            residual_weights: (1.0 / model.length_scale(), 1.0),
            row_scale: vec![1.0; m],
            vel_rhs_scaled: vec![0.0; m],
            max_residual: (0.0, 0),
            row_active: vec![true; m],
            dependent: Vec::new(),
            null_vectors: Vec::new(),
            lambda: vec![0.0; m],
            inv_inertia: model
                .bodies()
                .iter()
                .map(|b| b.inertia_b.try_inverse().unwrap_or_else(Mat3::zeros))
                .collect(),
        }
    }

    /// Every buffer the evaluation and the refill write, side by side.
    #[inline]
    pub(crate) fn split_mut(&mut self) -> RowsMut<'_> {
        RowsMut {
            kin: &self.kin,
            frames: &mut self.frames,
            frames_of: &mut self.frames_of,
            phi: &mut self.phi,
            vel_rhs: &mut self.vel_rhs,
            gamma: &mut self.gamma,
            jac: &mut self.jac,
            memory_next: &mut self.memory_next,
            max_residual: &mut self.max_residual,
            row_scale: &mut self.row_scale,
            vel_rhs_scaled: &mut self.vel_rhs_scaled,
            residual_weights: self.residual_weights,
            is_length: &self.is_length,
            row_active: &self.row_active,
            inv_inertia: &self.inv_inertia,
        }
    }

    slices! {
        /// The bodies' world kinematics at the last evaluation.
        kin: BodyKin<f64>;
        /// Residuals.
        phi: f64;
        /// Velocity right-hand sides.
        vel_rhs: f64;
        /// Acceleration right-hand sides.
        gamma: f64;
        /// Jacobian blocks.
        jac: Jac<f64>;
        /// Row scales of the current matrix (0 for an inactive row).
        row_scale: f64;
        /// Multipliers (unscaled).
        lambda: f64;
    }

    /// The bodies' world kinematics, to update from a state.
    #[inline]
    pub(crate) fn kin_mut(&mut self) -> &mut [BodyKin<f64>] {
        self.kin_of_solve = false;
        self.frames_of = None;
        &mut self.kin
    }

    /// The bodies' kinematics and the blocks' marker frames, to update
    /// their velocities alone at unchanged poses (the frames keep the
    /// fingerprint of their poses).
    #[inline]
    pub(crate) fn velocities_mut(&mut self) -> (&mut [BodyKin<f64>], &mut [MarkerKin<f64>]) {
        self.kin_of_solve = false;
        (&mut self.kin, &mut self.frames)
    }

    /// The configuration fingerprint of the marker frames and the bodies'
    /// orientations (`None` if they were written otherwise since).
    #[inline]
    pub(crate) fn frames_of(&self) -> Option<u64> {
        self.frames_of
    }

    /// Records that the kinematics are those of the state just solved.
    #[inline]
    pub(crate) fn mark_kin_of_solve(&mut self) {
        self.kin_of_solve = true;
    }

    /// The bodies' kinematics if they are still those of the last
    /// successful inverse-dynamics solve's state.
    #[inline]
    pub(crate) fn kin_of_solve(&self) -> Option<&[BodyKin<f64>]> {
        self.kin_of_solve.then_some(&self.kin[..])
    }

    /// The multipliers, to store a solve's.
    #[inline]
    pub(crate) fn lambda_mut(&mut self) -> &mut [f64] {
        &mut self.lambda
    }

    /// The multipliers taken out, for a computation that needs the rest of
    /// the workspace beside them; give them back with [`Rows::put_lambda`].
    pub(crate) fn take_lambda(&mut self) -> Vec<f64> {
        std::mem::take(&mut self.lambda)
    }

    /// Gives back the multipliers [`Rows::take_lambda`] took.
    pub(crate) fn put_lambda(&mut self, lambda: Vec<f64>) {
        self.lambda = lambda;
    }

    /// The constraints' memory at the last position-level evaluation.
    #[inline]
    pub(crate) fn memory_next(&self) -> &[f64] {
        &self.memory_next
    }

    /// Whether each equation's residual is a length.
    #[inline]
    pub(crate) fn is_length(&self) -> &[bool] {
        &self.is_length
    }

    /// Scaled velocity right-hand sides at the factorised configuration.
    #[inline]
    pub(crate) fn vel_rhs_scaled(&self) -> &[f64] {
        &self.vel_rhs_scaled
    }

    /// The inverse of each body's inertia (zero where singular).
    #[inline]
    pub(crate) fn inv_inertia(&self) -> &[Mat3] {
        &self.inv_inertia
    }

    /// The weights of length and angle residuals.
    #[inline]
    pub(crate) fn residual_weights(&self) -> (f64, f64) {
        self.residual_weights
    }

    /// Weights residuals by one over these tolerances (length, angle).
    pub(crate) fn set_tolerances(&mut self, length: f64, angle: f64) {
        self.residual_weights = (1.0 / length, 1.0 / angle);
    }

    /// Largest weighted residual of the last full evaluation, and its row.
    #[inline]
    pub(crate) fn max_residual(&self) -> (f64, usize) {
        self.max_residual
    }

    /// Which rows take part in the solves.
    #[inline]
    pub(crate) fn row_active(&self) -> &[bool] {
        &self.row_active
    }

    /// Whether any row is inactive.
    pub(crate) fn any_dropped(&self) -> bool {
        self.row_active.iter().any(|a| !a)
    }

    /// How many rows are inactive.
    pub(crate) fn dropped_count(&self) -> usize {
        self.row_active.iter().filter(|a| !**a).count()
    }

    /// Takes row `r` out of the solves (or back in); returns whether it was active.
    #[inline]
    pub(crate) fn set_active(&mut self, r: usize, active: bool) -> bool {
        std::mem::replace(&mut self.row_active[r], active)
    }

    /// Replaces the active set (to restore one saved before), returning the old.
    pub(crate) fn replace_active(&mut self, active: Vec<bool>) -> Vec<bool> {
        std::mem::replace(&mut self.row_active, active)
    }

    /// Equations found dependent by the last rank test.
    #[inline]
    pub(crate) fn dependent(&self) -> &[usize] {
        &self.dependent
    }

    /// Replaces the dependent equations, returning the old ones; their
    /// null directions are cleared.
    pub(crate) fn replace_dependent(&mut self, rows: Vec<usize>) -> Vec<usize> {
        self.null_vectors.clear();
        std::mem::replace(&mut self.dependent, rows)
    }

    /// Makes `found` the dependent equations in place of the last ones, as
    /// many or fewer, when the dependency moved to other rows along a
    /// motion: the rows dropped for the old ones are taken back (the policy
    /// then drops the new ones), and the null directions cleared.
    pub(crate) fn redecide(&mut self, found: Vec<usize>) {
        for &r in &self.dependent {
            if !found.contains(&r) {
                self.row_active[r] = true;
            }
        }
        self.replace_dependent(found);
    }

    /// Per dependent equation, the multiplier direction that changes no
    /// generalised force (m values each).
    #[inline]
    pub(crate) fn null_vectors(&self) -> &[f64] {
        &self.null_vectors
    }

    /// The null directions, to be recomputed (cleared, then grown by
    /// [`Rows::push_null_vector`]).
    pub(crate) fn clear_null_vectors(&mut self) {
        self.null_vectors.clear();
    }

    /// Appends one null direction of m zeros, returned to be filled, with
    /// the rows it is read against.
    pub(crate) fn push_null_vector(&mut self) -> (&mut [f64], &[bool], &[f64]) {
        let m = self.lambda.len();
        let start = self.null_vectors.len();
        self.null_vectors.resize(start + m, 0.0);
        (
            &mut self.null_vectors[start..],
            &self.row_active,
            &self.row_scale,
        )
    }
}
