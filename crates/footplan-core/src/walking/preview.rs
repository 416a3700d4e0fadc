//! ZMP preview control on the cart-table model (Kajita et al., ICRA 2003): the CoM as a
//! triple integrator driven by jerk, output the ZMP `p = x − (z_c / g) ẍ`, and the optimal
//! preview servo of Katayama et al. on the system augmented with the integrated error.
//!
//! The discrete algebraic Riccati equation is solved by the structure-preserving doubling
//! algorithm (quadratic convergence; a handful of 4×4 inversions), then checked by its residual.

use nalgebra::{Matrix3, Matrix4, RowVector3, Vector3, Vector4};
use serde::{Deserialize, Serialize};

use super::{GRAVITY, Result, WalkingError, positive};

/// Preview-controller options. `Default`: 100 Hz, 1.6 s preview, `Q_e = 1`, `R = 1e-6`
/// (Kajita's weights), CoM 0.45 m high.
///
/// ```
/// assert!(footplan_core::walking::PreviewOptions::default().validate().is_ok());
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PreviewOptions {
    /// Sample period, seconds.
    pub dt: f64,
    /// Constant CoM height of the pendulum, metres.
    pub com_height: f64,
    /// Preview horizon, seconds.
    pub preview_time: f64,
    /// Weight of the integrated ZMP error.
    pub q_error: f64,
    /// Weight of the jerk input.
    pub r_input: f64,
}

impl Default for PreviewOptions {
    fn default() -> Self {
        Self { dt: 0.01, com_height: 0.45, preview_time: 1.6, q_error: 1.0, r_input: 1e-6 }
    }
}

impl PreviewOptions {
    /// Checks the ranges (dt within (0, 0.1] s, preview at most 5 s and 2000 samples).
    ///
    /// ```
    /// let o = footplan_core::walking::PreviewOptions { dt: 0.0, ..Default::default() };
    /// assert!(o.validate().is_err());
    /// ```
    pub fn validate(&self) -> Result<()> {
        let bad = |n: &str, v: f64| Err(WalkingError::Option(format!("{n} out of range: {v}")));
        if !(positive(self.dt) && self.dt <= 0.1) {
            return bad("dt (s, (0, 0.1])", self.dt);
        }
        if !(positive(self.com_height) && self.com_height <= 10.0) {
            return bad("com_height (m, (0, 10])", self.com_height);
        }
        if !(positive(self.preview_time) && self.preview_time <= 5.0 && self.preview_time / self.dt <= 2000.0) {
            return bad("preview_time (s, (0, 5], at most 2000 samples)", self.preview_time);
        }
        if !(positive(self.q_error) && positive(self.r_input)) {
            return bad("q_error and r_input (> 0)", self.q_error.min(self.r_input));
        }
        Ok(())
    }
}

/// The preview controller's gains for one sample period and CoM height.
///
/// ```
/// use footplan_core::walking::{PreviewController, PreviewOptions};
/// let c = PreviewController::new(&PreviewOptions::default()).unwrap();
/// // A step of the reference: after it the ZMP has settled on it.
/// let refs: Vec<f64> = (0..600).map(|k| if k < 200 { 0.0 } else { 0.1 }).collect();
/// let (states, zmp) = c.track(&refs, [0.0; 3]);
/// assert!((zmp[599] - 0.1).abs() < 1e-4 && states.len() == 600);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct PreviewController {
    options: PreviewOptions,
    a: Matrix3<f64>,
    b: Vector3<f64>,
    c: RowVector3<f64>,
    gi: f64,
    gx: RowVector3<f64>,
    /// `gd[j - 1]` weighs the reference `j` samples ahead.
    gd: Vec<f64>,
}

impl PreviewController {
    /// Computes the gains. Errors: invalid options, or a Riccati solution that fails its check.
    ///
    /// ```
    /// let c = footplan_core::walking::PreviewController::new(&Default::default()).unwrap();
    /// assert_eq!(c.preview_gains().len(), 160);
    /// ```
    pub fn new(opts: &PreviewOptions) -> Result<PreviewController> {
        opts.validate()?;
        let t = opts.dt;
        let a = Matrix3::new(1.0, t, t * t / 2.0, 0.0, 1.0, t, 0.0, 0.0, 1.0);
        let b = Vector3::new(t * t * t / 6.0, t * t / 2.0, t);
        let c = RowVector3::new(1.0, 0.0, -opts.com_height / GRAVITY);
        // Augmented state [integrated error; Δx].
        let mut aa = Matrix4::zeros();
        aa[(0, 0)] = 1.0;
        let ca = c * a;
        for j in 0..3 {
            aa[(0, j + 1)] = ca[j];
            for i in 0..3 {
                aa[(i + 1, j + 1)] = a[(i, j)];
            }
        }
        let cb = (c * b)[0];
        let bb = Vector4::new(cb, b[0], b[1], b[2]);
        let mut q = Matrix4::zeros();
        q[(0, 0)] = opts.q_error;
        let r = opts.r_input;
        let p = solve_dare(&aa, &bb, &q, r)?;
        let s = r + (bb.transpose() * p * bb)[0];
        let k = (bb.transpose() * p * aa) / s;
        let gi = k[0];
        let gx = RowVector3::new(k[1], k[2], k[3]);
        let ac = aa - bb * k;
        let n = (opts.preview_time / t).round() as usize;
        let mut gd = Vec::with_capacity(n);
        gd.push(-gi);
        let mut x = -ac.transpose() * p * Vector4::new(1.0, 0.0, 0.0, 0.0);
        for _ in 1..n {
            gd.push((bb.transpose() * x)[0] / s);
            x = ac.transpose() * x;
        }
        Ok(PreviewController { options: *opts, a, b, c, gi, gx, gd })
    }

    /// The options the gains were made for.
    ///
    /// ```
    /// let c = footplan_core::walking::PreviewController::new(&Default::default()).unwrap();
    /// assert_eq!(c.options().dt, 0.01);
    /// ```
    pub fn options(&self) -> &PreviewOptions {
        &self.options
    }

    /// The preview gains `G_p(1..=N)` (they decay towards zero along the horizon).
    ///
    /// ```
    /// let c = footplan_core::walking::PreviewController::new(&Default::default()).unwrap();
    /// let g = c.preview_gains();
    /// assert!(g.last().unwrap().abs() < 1e-2 * g[0].abs());
    /// ```
    pub fn preview_gains(&self) -> &[f64] {
        &self.gd
    }

    /// Tracks the reference `refs` (one value per sample) along one axis from the state
    /// `[position, velocity, acceleration]`; the reference is held at its last value beyond
    /// the end, and the pendulum works relative to the first reference (shift invariance). Returns the state and the cart-table ZMP `C x` at every sample.
    ///
    /// ```
    /// let c = footplan_core::walking::PreviewController::new(&Default::default()).unwrap();
    /// let (s, z) = c.track(&[0.2; 50], [0.2, 0.0, 0.0]);
    /// assert!(s.iter().all(|x| (x[0] - 0.2).abs() < 1e-12) && (z[49] - 0.2).abs() < 1e-12);
    /// ```
    pub fn track(&self, refs: &[f64], x0: [f64; 3]) -> (Vec<[f64; 3]>, Vec<f64>) {
        let [(s, z), _] = self.track_xy([refs, refs], [x0, x0]);
        (s, z)
    }

    /// [`Self::track`] for two axes at once (x and y share the gains; one pass over them).
    ///
    /// ```
    /// let c = footplan_core::walking::PreviewController::new(&Default::default()).unwrap();
    /// let [(sx, _), (sy, _)] = c.track_xy([&[0.1; 20], &[-0.1; 20]], [[0.1, 0.0, 0.0], [-0.1, 0.0, 0.0]]);
    /// assert!((sx[19][0] - 0.1).abs() < 1e-12 && (sy[19][0] + 0.1).abs() < 1e-12);
    /// ```
    #[allow(clippy::type_complexity)]
    pub fn track_xy(&self, refs: [&[f64]; 2], x0: [[f64; 3]; 2]) -> [(Vec<[f64; 3]>, Vec<f64>); 2] {
        let n = refs[0].len().min(refs[1].len());
        let m = self.gd.len();
        // Work relative to the first reference: the truncated preview sum does not cancel the
        // state feedback exactly, so absolute coordinates would cause a start-up transient.
        // The shifted references are padded with their last value once, so the preview sum
        // is a dot product of two slices.
        let mut pads = [Vec::new(), Vec::new()];
        let mut offs = [0.0; 2];
        let mut xs = [Vector3::zeros(); 2];
        for a in 0..2 {
            let o = refs[a].first().copied().unwrap_or(0.0);
            offs[a] = o;
            xs[a] = Vector3::new(x0[a][0] - o, x0[a][1], x0[a][2]);
            let last = refs[a].get(n.wrapping_sub(1)).copied().unwrap_or(o) - o;
            let mut p: Vec<f64> = Vec::with_capacity(n + m + 1);
            p.extend(refs[a][..n].iter().map(|r| r - o));
            p.resize(n + m + 1, last);
            pads[a] = p;
        }
        let mut out = [(Vec::with_capacity(n), Vec::with_capacity(n)), (Vec::with_capacity(n), Vec::with_capacity(n))];
        let mut err = [0.0; 2];
        let gd4 = m / 4 * 4;
        for k in 0..n {
            let (ax, ay) = (&pads[0][k + 1..k + 1 + m], &pads[1][k + 1..k + 1 + m]);
            // Four partial sums per axis: independent chains the CPU can overlap.
            let (mut sx, mut sy) = ([0.0; 4], [0.0; 4]);
            for j in (0..gd4).step_by(4) {
                for l in 0..4 {
                    sx[l] += self.gd[j + l] * ax[j + l];
                    sy[l] += self.gd[j + l] * ay[j + l];
                }
            }
            for j in gd4..m {
                sx[0] += self.gd[j] * ax[j];
                sy[0] += self.gd[j] * ay[j];
            }
            let pv = [sx.iter().sum::<f64>(), sy.iter().sum::<f64>()];
            for a in 0..2 {
                let x = xs[a];
                let p = (self.c * x)[0];
                out[a].0.push([x[0] + offs[a], x[1], x[2]]);
                out[a].1.push(p + offs[a]);
                err[a] += p - pads[a][k];
                let u = -self.gi * err[a] - (self.gx * x)[0] - pv[a];
                xs[a] = self.a * x + self.b * u;
            }
        }
        out
    }
}

/// Solves `P = AᵀPA − AᵀPB(R + BᵀPB)⁻¹BᵀPA + Q` for a single input by doubling, and checks
/// the relative residual.
fn solve_dare(a: &Matrix4<f64>, b: &Vector4<f64>, q: &Matrix4<f64>, r: f64) -> Result<Matrix4<f64>> {
    let mut ak = *a;
    let mut gk = b * b.transpose() / r;
    let mut hk = *q;
    let id = Matrix4::identity();
    for _ in 0..100 {
        // LU solves, not an explicit inverse: I + G H is badly conditioned (R is tiny).
        let lu = (id + gk * hk).lu();
        let singular = || WalkingError::Riccati("singular matrix in the doubling iteration".into());
        let wa = lu.solve(&ak).ok_or_else(singular)?;
        let wg = lu.solve(&gk).ok_or_else(singular)?;
        let a1 = ak * wa;
        let g1 = gk + ak * wg * ak.transpose();
        let h1 = hk + ak.transpose() * hk * wa;
        let change = (h1 - hk).norm() / h1.norm().max(1e-300);
        ak = a1;
        gk = 0.5 * (g1 + g1.transpose());
        hk = 0.5 * (h1 + h1.transpose());
        if change < 1e-14 {
            break;
        }
    }
    // A few plain Riccati steps polish the round-off of the doubling.
    let step = |p: &Matrix4<f64>| {
        let s = r + (b.transpose() * p * b)[0];
        let pa = b.transpose() * p * a;
        let next = a.transpose() * p * a - pa.transpose() * pa / s + q;
        0.5 * (next + next.transpose())
    };
    let mut p = hk;
    for _ in 0..20 {
        p = step(&p);
    }
    // Relative to the size of the terms, whose cancellation bounds the attainable accuracy.
    let scale = (a.transpose() * p * a).norm() + q.norm();
    let rel = (step(&p) - p).norm() / scale.max(1e-300);
    if !(rel.is_finite() && rel < 1e-9) {
        return Err(WalkingError::Riccati(format!("Riccati residual {rel:.3e} too large")));
    }
    Ok(p)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn riccati_solution_satisfies_the_equation_and_stabilises() {
        let o = PreviewOptions::default();
        let c = PreviewController::new(&o).expect("gains");
        // Closed loop x+ = (A - B Gx) x has its poles inside the unit circle (with the integral
        // state): simulate a disturbance and see it decay.
        let refs = vec![0.0; 2000];
        let (s, _) = c.track(&refs, [0.05, 0.1, 0.0]);
        assert!(s[1999][0].abs() < 1e-6 && s[1999][1].abs() < 1e-6, "{:?}", s[1999]);
        // Kajita's observation: the first preview gain equals -G_i.
        assert_eq!(c.preview_gains()[0], -c.gi);
    }

    #[test]
    fn preview_tracks_a_staircase_closely() {
        let c = PreviewController::new(&PreviewOptions::default()).expect("gains");
        let refs: Vec<f64> = (0..1200).map(|k| 0.1 * (k / 80) as f64).collect();
        let (_, z) = c.track(&refs, [0.0; 3]);
        // With a 1.6 s preview the ZMP leaves each step early and overshoots a little only.
        let err = z.iter().zip(&refs).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
        assert!(err < 0.1, "{err}");
        assert!((z[1199] - refs[1199]).abs() < 0.05);
    }
}
