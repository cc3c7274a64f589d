//! Hydrostatic loading of one particle with the extended truncated-sphere
//! model, for the four parameter sets of Persson2015, Table 1.
//!
//! Six equal contacts at distance `r` from the centre, a cubic Voronoi cell
//! of side `2 r` (volume `8 r^3`, face area `4 r^2`), engineering strain
//! `1 - r / R_p0` from 0 to 30 %. Writes
//! `docs/truncated_sphere_hydrostatic.csv` (every point) and
//! `docs/truncated_sphere_hydrostatic.svg` (force per contact against
//! strain, with the regime switches marked).
//!
//! Run from the repository root: `cargo run --example hydrostatic`.

use demcontact::truncated_sphere::{
    hydrostatic_load, Material, Options, Params, ParticleState, PressureBranch, RadiusRegime,
};
use plotters::prelude::*;
use std::fmt::Write as _;

/// Persson2015, Table 1: name, R_p0 (m), H (Pa), kappa (Pa), phi_0.
const TABLE1: [(&str, f64, f64, f64, f64); 4] = [
    ("MCC (P)", 0.469e-3, 97.9e6, 6.25e9, 0.105),
    ("MCC (NP)", 0.469e-3, 97.9e6, 6.25e9, 0.0),
    ("MCC/LAC (P)", 0.522e-3, 53.1e6, 4.17e9, 0.179),
    ("MCC/LAC (NP)", 0.522e-3, 53.1e6, 4.17e9, 0.0),
];

const STEPS: usize = 600;
const MAX_STRAIN: f64 = 0.3;

struct Curve {
    name: &'static str,
    points: Vec<(f64, f64)>,
    /// (strain, force) at the first point past each switch.
    switches: Vec<(f64, f64)>,
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut csv = String::from(
        "set,strain,r_over_rp0,radius_over_rp0,force_n,pressure_pa,x,regime,pressure_branch,face_capped\n",
    );
    let mut curves = Vec::new();
    for &(name, r0, h, kappa, phi) in &TABLE1 {
        let params = Params::new(Material::new(r0, phi, h, kappa), Options::default())?;
        let params32 = Params::new(
            Material::new(r0 as f32, phi as f32, h as f32, kappa as f32),
            Options::default(),
        )?;
        let mut state32 = ParticleState::<f32>::new();
        let (mut worst32, mut worst32_beyond_2) = (0.0f64, 0.0f64);
        let mut state = ParticleState::new();
        let mut points = Vec::new();
        let mut switches = Vec::new();
        let mut last: Option<(PressureBranch, RadiusRegime, u32)> = None;
        for i in 0..=STEPS {
            let strain = MAX_STRAIN * i as f64 / STEPS as f64;
            let r = r0 * (1.0 - strain);
            let (out, force) = hydrostatic_load(&params, &mut state, r)?;
            let (_, force32) = hydrostatic_load(&params32, &mut state32, r as f32)?;
            if force > 0.0 {
                let e = (force32 as f64 / force - 1.0).abs();
                worst32 = worst32.max(e);
                if strain >= 0.02 {
                    worst32_beyond_2 = worst32_beyond_2.max(e);
                }
            }
            let now = (out.branch, out.regime, out.face_capped);
            if let Some(l) = last {
                if l != now {
                    switches.push((strain, force));
                }
            }
            last = Some(now);
            points.push((strain, force));
            writeln!(
                csv,
                "{name},{strain:.6},{:.9},{:.9},{force:.9e},{:.9e},{:.9},{},{},{}",
                r / r0,
                out.radius / r0,
                out.pressure,
                out.x,
                match out.regime {
                    RadiusRegime::TruncatedSphere => "truncated_sphere",
                    RadiusRegime::Extrapolated => "extrapolated",
                },
                match out.branch {
                    PressureBranch::Hardness => "hardness",
                    PressureBranch::Interpolated => "interpolated",
                    PressureBranch::Bulk => "bulk",
                },
                out.face_capped
            )?;
        }
        println!(
            "{name}: lambda = {:.7}, X_c = {:.6}, r_c/R_p0 = {:.5}, r_m/R_p0 = {:.5}, xi = {:.5}, \
             F(30 %) = {:.1} N, switches at strain {:?}, f32 vs f64: max rel. {worst32:.1e} \
             (from 2 % strain: {worst32_beyond_2:.1e})",
            params.lambda(),
            params.x_c(),
            params.r_c() / r0,
            params.r_m() / r0,
            params.xi(),
            points.last().map_or(0.0, |p| p.1),
            switches.iter().map(|s| s.0).collect::<Vec<_>>()
        );
        curves.push(Curve {
            name,
            points,
            switches,
        });
    }
    std::fs::create_dir_all("docs")?;
    std::fs::write("docs/truncated_sphere_hydrostatic.csv", csv)?;

    let root =
        SVGBackend::new("docs/truncated_sphere_hydrostatic.svg", (900, 600)).into_drawing_area();
    root.fill(&WHITE)?;
    let f_max = curves
        .iter()
        .flat_map(|c| c.points.iter().map(|p| p.1))
        .fold(0.0, f64::max);
    let mut chart = ChartBuilder::on(&root)
        .caption(
            "Extended truncated-sphere model, hydrostatic loading (Persson2015, Table 1)",
            ("sans-serif", 20),
        )
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(70)
        .build_cartesian_2d(0.0..MAX_STRAIN * 100.0, 0.0..f_max * 1.05)?;
    chart
        .configure_mesh()
        .x_desc("engineering strain 1 - r / R_p0 (%)")
        .y_desc("normal force per contact (N)")
        .draw()?;
    let colours = [RED, BLUE, GREEN, MAGENTA];
    for (curve, &colour) in curves.iter().zip(&colours) {
        chart
            .draw_series(LineSeries::new(
                curve.points.iter().map(|&(e, f)| (e * 100.0, f)),
                colour.stroke_width(2),
            ))?
            .label(curve.name)
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(2))
            });
        chart.draw_series(
            curve
                .switches
                .iter()
                .map(|&(e, f)| Circle::new((e * 100.0, f), 4, colour.filled())),
        )?;
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperLeft)
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()?;
    root.draw(&Text::new(
        "dots: switches, in order V = V1, X = X_c (R = sqrt(2) r), contact area = face area (near r_m), V = V2",
        (90, 575),
        ("sans-serif", 14),
    ))?;
    root.present()?;
    println!(
        "wrote docs/truncated_sphere_hydrostatic.csv and docs/truncated_sphere_hydrostatic.svg"
    );
    Ok(())
}
