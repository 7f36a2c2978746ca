//! Published reference values (docs/VERIFICATION.md) that the checks compare with. Independent of this
//! crate's computations: closed forms and tables from the literature.

/// First-mode eigenvalue λ = ω L² sqrt(ρ/D) of the paper's plate (ν = 0.3, W/L = 0.5), from
/// two independent converged Kirchhoff computations.
pub const PAPER_PLATE_LAMBDA: f64 = 3.4392;

/// First root of cos β cosh β = -1 (clamped-free beam): ω₁ = β₁² sqrt(D/(ρL⁴)).
pub const CANTILEVER_BETA1: f64 = 1.875_104_068_711_961;

/// Rotating cantilever beam with hub radius 0 (Wright et al. 1982): (γ, λ) with
/// γ = Ω sqrt(ρL⁴/D) and λ = ω sqrt(ρL⁴/D), first flapwise mode.
pub const ROTATING_BEAM: [(f64, f64); 7] = [
    (0.0, 3.5160),
    (1.0, 3.6816),
    (2.0, 4.1373),
    (3.0, 4.7973),
    (4.0, 5.5850),
    (5.0, 6.4495),
    (10.0, 11.2023),
];
