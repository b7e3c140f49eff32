//! The linear model alone: the paper's car (Matos et al., Table 1), its modes, the design
//! criteria the paper cites, and its exact response to the paper's trunk pulse.
//!
//! `cargo run --example linear_model [SCENE]`

use halfcar::linear::{modes, response};
use halfcar::{criteria, series, Scene};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "scenes/baja-paper.toml".into());
    let scene = Scene::load(&path)?;
    println!("{}", scene.name());

    let modes = modes(scene.vehicle()).unwrap();
    for m in &modes {
        println!(
            "{:?}: {:.3} Hz undamped, {:.3} Hz damped at ζ = {:.3}, node {:.3} m from the CG",
            m.kind, m.frequency_hz, m.damped_frequency_hz, m.damping_ratio, m.node_x_m
        );
    }
    for c in criteria::evaluate(scene.vehicle(), &modes) {
        println!("[{}] {}", if c.pass { "pass" } else { "fail" }, c.name);
    }

    let r = response::respond(&scene)?;
    let onset_s = scene.rear_input_onset_s()?;
    let settle = series::settle_time_s(&r.t_s, &r.heave_m, &r.pitch_rad, onset_s);
    println!(
        "peak heave {:+.4} m, peak pitch {:+.4} rad, settled {} after the rear input",
        r.peak_heave_m(),
        r.peak_pitch_rad(),
        settle.map_or("never".to_string(), |t| format!("{t:.3} s"))
    );
    Ok(())
}
