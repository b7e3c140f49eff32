//! `halfcar modes SCENE [--json]`.

use anyhow::Result;
use halfcar::linear::modes;
use halfcar::{criteria, AxleId, Scene};
use serde_json::json;
use std::path::PathBuf;

/// Arguments of `halfcar modes`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Scene file (TOML).
    pub scene: PathBuf,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
}

pub fn run(args: Args) -> Result<()> {
    let scene = Scene::load(&args.scene)?;
    let v = &scene.vehicle();
    let modes = modes(v);
    let criteria = criteria::evaluate(v, &modes);
    let axle = |id: AxleId| {
        let a = v.axle(id);
        json!({
            "stiffness_n_per_m": a.stiffness_n_per_m,
            "damping_ns_per_m": a.damping_ns_per_m,
            "damping_ratio": v.damping_ratio(id),
            "static_load_n": v.static_load_n(id),
            "static_sag_m": v.static_sag_m(id),
            "ride_frequency_hz": v.ride_frequency_hz(id),
            "cg_distance_m": a.cg_distance_m,
        })
    };
    if args.json {
        super::print_json(&json!({
            "modes": modes,
            "axles": {"front": axle(AxleId::Front), "rear": axle(AxleId::Rear)},
            "criteria": criteria,
            "scene": scene.name(),
        }));
        return Ok(());
    }
    println!("{}\n", scene.name());
    let w = modes
        .iter()
        .map(|m| m.kind.name().len())
        .max()
        .unwrap_or(0)
        .max(7);
    println!(
        "{:<w$} {:>9} {:>12} {:>9} {:>11} {:>16}",
        "mode", "f_n (Hz)", "f_damped (Hz)", "zeta", "Y/Θ (m)", "centre x (m)"
    );
    for m in &modes {
        let place = if m.node_x_m >= 0.0 { "ahead" } else { "behind" };
        println!(
            "{:<w$} {:>9.3} {:>12.3} {:>9.3} {:>11.3} {:>8.3} {}",
            m.kind.name(),
            m.frequency_hz,
            m.damped_frequency_hz,
            m.damping_ratio,
            m.amplitude_ratio_m,
            m.node_x_m,
            place
        );
    }
    println!(
        "\n{:<6} {:>12} {:>12} {:>8} {:>13} {:>12}",
        "axle", "k (N/m)", "c (N·s/m)", "zeta", "load (N)", "f_ride (Hz)"
    );
    for id in AxleId::BOTH {
        let a = v.axle(id);
        println!(
            "{:<6} {:>12.2} {:>12.2} {:>8.3} {:>13.1} {:>12.3}",
            id.name(),
            a.stiffness_n_per_m,
            a.damping_ns_per_m,
            v.damping_ratio(id),
            v.static_load_n(id),
            v.ride_frequency_hz(id)
        );
    }
    println!("\ncriteria:");
    for c in &criteria {
        let range = match (c.min, c.max) {
            (Some(a), Some(b)) => format!("{a}–{b}"),
            (Some(a), None) => format!(">= {a}"),
            (None, Some(b)) => format!("<= {b}"),
            (None, None) => "any".into(),
        };
        println!(
            "  [{}] {}: {:.3} {} (allowed {})\n         source: {}",
            if c.pass { "pass" } else { "FAIL" },
            c.name,
            c.value,
            if c.unit == "1" { "" } else { c.unit },
            range,
            c.source
        );
    }
    Ok(())
}
