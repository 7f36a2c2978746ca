//! Shared helpers of the integration tests: the paper's spin-up and a driver loop.
#![allow(dead_code)]

pub mod field;

use flexplate::plate::integrator::jacobi_energy;
use flexplate::plate::system::Combination;
use flexplate::{HubMotion, Outputs, Params, Plate};

/// The paper's spin-up about a2 (see [`HubMotion::paper_spin_up`]).
pub fn spin_up(t: f64, period: f64, omega: f64) -> HubMotion {
    HubMotion::paper_spin_up(t, period, omega)
}

/// Runs `plate` over [0, t_end] with communication step `h`, hub motion `hub(t)` held over
/// each step (as an FMU master does), and returns (t, outputs) after each step, or the error.
pub fn run(
    plate: &mut Plate,
    h: f64,
    t_end: f64,
    hub: impl Fn(f64) -> HubMotion,
) -> Result<Vec<(f64, Outputs)>, flexplate::Error> {
    let steps = (t_end / h).round() as usize;
    let mut out = Vec::with_capacity(steps);
    plate.start_at(0.0, hub(0.0))?;
    for k in 0..steps {
        let t = k as f64 * h;
        plate.set_hub(hub(t))?;
        plate.do_step(h)?;
        out.push((t + h, plate.outputs()));
    }
    Ok(out)
}

/// The paper plate on an `nx × ny` mesh with internal step `dt`.
pub fn paper(nx: i32, ny: i32, dt: f64) -> Params {
    Params {
        n_elements_length: nx,
        n_elements_width: ny,
        max_internal_step: dt,
        ..Default::default()
    }
}

/// A plate released from rest at a constant 3-axis spin ω = (0.5, 6, -1) rad/s, where it
/// vibrates about the rotating equilibrium (the energy tests), and its Jacobi integral then.
/// Integrated by the trapezoidal rule (ρ∞ = 1), which conserves that integral; ρ∞ < 1 would
/// dissipate it.
pub fn released_in_three_axis_spin(p: &Params) -> (Plate, f64) {
    let trapezoidal = Params {
        spectral_radius: 1.0,
        ..p.clone()
    };
    let mut plate = Plate::try_new(&trapezoidal).unwrap();
    let hub = HubMotion {
        omega: [0.5, 6.0, -1.0],
        ..Default::default()
    };
    plate.start_at(0.0, hub).unwrap();
    let e0 = jacobi_energy(plate.system(), plate.state());
    (plate, e0)
}

/// sqrt(D / (ρ L⁴)): the frequency unit of the beam tables.
pub fn beam_unit(p: &Params) -> f64 {
    (p.bending_stiffness() / (p.areal_density * p.length.powi(4))).sqrt()
}

pub fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// The six root loads (forces, then moments) of `o`.
pub fn root_loads(o: &Outputs) -> [f64; 6] {
    let r = &o.root;
    [
        r.force[0],
        r.force[1],
        r.force[2],
        r.moment[0],
        r.moment[1],
        r.moment[2],
    ]
}

/// The quasi-static deflection at the hub motion `hub` (plate frame, at O_p): k(hub) q =
/// f(hub), by a dense LU.
pub fn quasi_static(p: &Params, hub: &HubMotion) -> (Plate, Vec<f64>) {
    let plate = Plate::try_new(p).unwrap();
    let q = quasi_static_of(&plate, hub);
    (plate, q)
}

/// [`quasi_static`] of an existing plate.
pub fn quasi_static_of(plate: &Plate, hub: &HubMotion) -> Vec<f64> {
    let sys = plate.system();
    let mut kv = vec![0.0; sys.pattern().nnz()];
    sys.assemble_into(hub, Combination::STIFFNESS, &mut kv);
    let k = sys.pattern().to_dense(&kv);
    let mut f = vec![0.0; sys.n()];
    sys.load_into(hub, &mut f);
    let q = k.lu().solve(&nalgebra::DVector::from_vec(f)).unwrap();
    q.as_slice().to_vec()
}
