//! The design report: one self-contained HTML file (`report.html`) with the figures embedded
//! as base64 PNG data URIs. It gathers what the other modules compute — modes, criteria,
//! engine beside linear, frequency response, ride comfort on an ISO 8608 road — and the
//! validity verdict, for one scene.

pub mod figures;
pub mod time_criteria;

use crate::comfort::{self, Comfort, ComfortError};
use crate::compare::CompareFigure;
use crate::compare::{compare, CompareError, CompareOptions, Comparison};
use crate::criteria::{self, Criterion};
use crate::linear::frf::{frf_scene, notches_hz, FrequencyResponse};
use crate::linear::response::{respond, ResponseError};
use crate::linear::{modes, Mode};
use crate::output::{write_atomic, WriteError};
use crate::plot::{self, PlotError};
use crate::road::random::class_letter;
use crate::scene::spec::{ObstacleSpec, RunSpec};
use crate::scene::{Obstacle, Scene, SceneError};
use crate::vehicle::AxleId;
use figures::{ComfortFigure, FrfFigure, ModeShapesFigure, RoadInputFigure};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// A report could not be made.
#[derive(Debug, thiserror::Error)]
pub enum ReportError {
    /// The comparison failed (the engine diverged, or the linear model could not be solved).
    #[error(transparent)]
    Compare(#[from] CompareError),
    /// The linear model of the comfort run could not be solved.
    #[error(transparent)]
    Linear(#[from] ResponseError),
    /// A figure could not be drawn.
    #[error(transparent)]
    Plot(#[from] PlotError),
    /// The report could not be written.
    #[error(transparent)]
    Write(#[from] WriteError),
    /// The comfort run's scene is out of range (its road seed or length).
    #[error("the ride-comfort road: {0}")]
    Scene(#[from] SceneError),
    /// The comfort measures could not be computed.
    #[error(transparent)]
    Comfort(#[from] ComfortError),
}

/// Settings of the report's ride-comfort run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReportOptions {
    /// Thresholds of the validity verdict.
    pub compare: CompareOptions,
    /// ISO 8608 class of the comfort road, 1 = A … 8 = H. Default 3 (C).
    pub road_class_k: u8,
    /// Seed of the comfort road. Default 1.
    pub road_seed: u64,
    /// Duration of the comfort run, s. Default 20.
    pub comfort_duration_s: f64,
}

impl Default for ReportOptions {
    fn default() -> Self {
        Self {
            compare: CompareOptions::default(),
            road_class_k: 3,
            road_seed: 1,
            comfort_duration_s: 20.0,
        }
    }
}

/// Timestep of the comfort run, s: W_k needs ≥ 400 Hz sampling ([`comfort::MIN_SAMPLE_RATE_HZ`]).
pub const COMFORT_TIMESTEP_S: f64 = 1e-3;
/// The start of the comfort run left out of a_w and VDV, s: the road's taper and the W_k
/// high pass's start-up (time constant ≈ 0.56 s).
pub const COMFORT_SKIP_S: f64 = 2.0;

/// The ride-comfort run on an ISO 8608 road.
#[derive(Debug, Clone)]
pub struct ComfortRun {
    /// The scene that was run (the report's car on the random road).
    pub scene: Scene,
    /// Time, s.
    pub t_s: Vec<f64>,
    /// Seat acceleration of the linear model, m/s².
    pub seat_m_s2: Vec<f64>,
    /// Its W_k-weighted version, m/s².
    pub weighted_m_s2: Vec<f64>,
    /// The measures.
    pub comfort: Comfort,
}

/// Everything the report shows.
#[derive(Debug, Clone)]
pub struct Report {
    /// The scene.
    pub scene: Scene,
    /// The modes of the linear model.
    pub modes: Vec<Mode>,
    /// The design criteria from the modes and the vehicle.
    pub criteria: Vec<Criterion>,
    /// The criteria from the time response.
    pub time_criteria: Vec<Criterion>,
    /// Engine beside linear.
    pub comparison: Comparison,
    /// Frequency response at the scene speed (`None` at zero speed).
    pub frf: Option<FrequencyResponse>,
    /// Ride comfort on the ISO 8608 road (`None` at zero speed).
    pub comfort: Option<ComfortRun>,
    /// The options used.
    pub options: ReportOptions,
}

/// The comfort scene: the report's car at its speed over an ISO 8608 road that starts under
/// the front wheel and is long enough for the whole run and the rear wheel. `None` at zero
/// speed.
pub fn comfort_scene(scene: &Scene, options: &ReportOptions) -> Result<Option<Scene>, SceneError> {
    let v = scene.run.speed_m_s();
    if v <= 0.0 {
        return Ok(None);
    }
    let letter = class_letter(options.road_class_k);
    let road = ObstacleSpec {
        at_m: Some(0.0),
        length_m: Some(v * options.comfort_duration_s + scene.vehicle.wheelbase_m() + 5.0),
        class: Some(letter.to_string()),
        seed: Some(i64::try_from(options.road_seed).unwrap_or(-1)),
        ..ObstacleSpec::new("random")
    };
    let run = RunSpec {
        speed_kmh: scene.run.speed_kmh,
        duration_s: options.comfort_duration_s,
        timestep_s: COMFORT_TIMESTEP_S,
    };
    let name = format!("{} on an ISO 8608 class {letter} road", scene.name);
    scene.on_road(&name, run, vec![road]).map(Some)
}

/// Runs the comfort scene through the linear model and weights its seat acceleration.
pub fn comfort_run(
    scene: &Scene,
    options: &ReportOptions,
) -> Result<Option<ComfortRun>, ReportError> {
    let Some(s) = comfort_scene(scene, options)? else {
        return Ok(None);
    };
    let r = respond(&s)?;
    let (c, weighted) = comfort::evaluate(
        &r.seat_acceleration_m_s2,
        COMFORT_TIMESTEP_S,
        COMFORT_SKIP_S,
    )?;
    Ok(Some(ComfortRun {
        scene: s,
        t_s: r.t_s,
        seat_m_s2: r.seat_acceleration_m_s2,
        weighted_m_s2: weighted,
        comfort: c,
    }))
}

/// Computes everything the report shows.
pub fn build(scene: &Scene, options: &ReportOptions) -> Result<Report, ReportError> {
    let modes = modes(&scene.vehicle);
    let criteria = criteria::evaluate(&scene.vehicle, &modes);
    let comparison = compare(scene, &options.compare)?;
    let onset_s = comparison.engine.rear_input_start_s;
    let time_criteria = time_criteria::evaluate(scene, &comparison.linear, onset_s);
    let frf = frf_scene(scene, 0.2, 30.0, 800).ok();
    let comfort = comfort_run(scene, options)?;
    Ok(Report {
        scene: scene.clone(),
        modes,
        criteria,
        time_criteria,
        comparison,
        frf,
        comfort,
        options: *options,
    })
}

/// Standard base64 (RFC 4648 §4, with padding).
pub fn base64(bytes: &[u8]) -> String {
    const ALPHABET: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut out = String::with_capacity(bytes.len().div_ceil(3) * 4);
    for chunk in bytes.chunks(3) {
        let b = [
            chunk[0],
            *chunk.get(1).unwrap_or(&0),
            *chunk.get(2).unwrap_or(&0),
        ];
        let n = (b[0] as u32) << 16 | (b[1] as u32) << 8 | b[2] as u32;
        for i in 0..4 {
            if i <= chunk.len() {
                out.push(ALPHABET[(n >> (18 - 6 * i) & 63) as usize] as char);
            } else {
                out.push('=');
            }
        }
    }
    out
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

fn img(bytes: &[u8], alt: &str) -> String {
    format!(
        "<img alt=\"{}\" src=\"data:image/png;base64,{}\">",
        esc(alt),
        base64(bytes)
    )
}

/// A number for a table: scientific below 1e-3 and from 1e6, else up to four decimals with
/// trailing zeros dropped.
fn num(v: f64) -> String {
    if v == 0.0 {
        "0".into()
    } else if !v.is_finite() {
        "—".into()
    } else if v.abs() >= 1e6 || v.abs() < 1e-3 {
        format!("{v:.3e}")
    } else {
        let s = format!("{v:.4}");
        let s = s.trim_end_matches('0').trim_end_matches('.');
        s.to_string()
    }
}

fn describe(o: &Obstacle) -> String {
    if let Obstacle::Profile {
        at_m,
        file,
        dx_m,
        heights,
    } = o
    {
        return format!(
            "measured profile {} from {at_m} m, {:.2} m long ({} samples every {:.4} m)",
            file.display(),
            dx_m * heights.len().saturating_sub(1) as f64,
            heights.len(),
            dx_m
        );
    }
    match *o {
        Obstacle::Profile { .. } => unreachable!("handled above"),
        Obstacle::Log { at_m, diameter_m } => format!("log, {diameter_m} m diameter at {at_m} m"),
        Obstacle::Bump { at_m, height_m, length_m } => {
            format!("bump (haversine), {height_m} m high, {length_m} m long, at {at_m} m")
        }
        Obstacle::Step { at_m, height_m } => format!("step of {height_m} m at {at_m} m"),
        Obstacle::Pothole { at_m, depth_m, length_m } => {
            format!("pothole, {depth_m} m deep, {length_m} m long, at {at_m} m")
        }
        Obstacle::Ramp { at_m, height_m, length_m } => {
            format!("ramp, {height_m} m over {length_m} m, at {at_m} m")
        }
        Obstacle::Washboard { at_m, amplitude_m, wavelength_m, count } => format!(
            "washboard, {count} waves of {wavelength_m} m, amplitude {amplitude_m} m, at {at_m} m"
        ),
        Obstacle::Pulse { amplitude_m, omega_rad_s, start_s, rear_lag_s } => format!(
            "pulse at the wheel centres (the paper's input): A = {amplitude_m} m, ω = {omega_rad_s} rad/s, from {start_s} s, rear {rear_lag_s:.3} s later"
        ),
        Obstacle::Random { at_m, length_m, class_k, seed } => format!(
            "ISO 8608 random road, class {}, {length_m:.1} m from {at_m} m, seed {seed}",
            class_letter(class_k)
        ),
    }
}

fn criteria_table(out: &mut String, rows: &[Criterion]) {
    out.push_str("<table><tr><th>criterion</th><th>value</th><th>allowed</th><th>unit</th><th>verdict</th><th>source</th></tr>\n");
    for c in rows {
        let allowed = match (c.min, c.max) {
            (Some(a), Some(b)) => format!("{} – {}", num(a), num(b)),
            (Some(a), None) => format!("≥ {}", num(a)),
            (None, Some(b)) => format!("≤ {}", num(b)),
            (None, None) => "—".into(),
        };
        let _ = writeln!(
            out,
            "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td class=\"{}\">{}</td><td>{}</td></tr>",
            esc(&c.name),
            num(c.value),
            allowed,
            esc(c.unit),
            if c.pass { "pass" } else { "fail" },
            if c.pass { "pass" } else { "fail" },
            esc(&c.source)
        );
    }
    out.push_str("</table>\n");
}

/// Names of the report's sections, in order (each is an `<h2 id=…>`).
pub const SECTIONS: [(&str, &str); 8] = [
    ("vehicle", "Vehicle and scene"),
    ("modes", "Modes"),
    ("criteria", "Design criteria"),
    ("road-input", "Road input (paper Fig. 4)"),
    ("response", "Response: engine beside linear (paper Fig. 5)"),
    ("frf", "Frequency response"),
    ("comfort", "Ride comfort (ISO 2631-1) on an ISO 8608 road"),
    ("verdict", "Validity of the linear model"),
];

/// Renders the report as HTML, with every figure embedded.
pub fn to_html(r: &Report) -> Result<String, ReportError> {
    let s = &r.scene;
    let v = &s.vehicle;
    let mut h = String::new();
    let _ = write!(
        h,
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>halfcar report: {}</title>\n<style>\n{}\n</style></head><body>\n<h1>Design report: {}</h1>\n<p class=\"meta\">Generated by halfcar {} from the scene file. Axes: x forward, y up, pitch positive nose up; the linear model is Matos et al., CILAMCE 2020.</p>\n<nav>",
        esc(&s.name),
        CSS,
        esc(&s.name),
        env!("CARGO_PKG_VERSION")
    );
    for (id, title) in SECTIONS {
        let _ = write!(h, "<a href=\"#{id}\">{title}</a> ");
    }
    h.push_str("</nav>\n");
    let section = |h: &mut String, i: usize| {
        let _ = writeln!(h, "<h2 id=\"{}\">{}</h2>", SECTIONS[i].0, SECTIONS[i].1);
    };

    // 1. Vehicle and scene.
    section(&mut h, 0);
    h.push_str("<table><tr><th>quantity</th><th>front</th><th>rear</th></tr>\n");
    let axle_row = |h: &mut String, name: &str, f: &dyn Fn(AxleId) -> String| {
        let _ = writeln!(
            h,
            "<tr><td>{name}</td><td>{}</td><td>{}</td></tr>",
            f(AxleId::Front),
            f(AxleId::Rear)
        );
    };
    axle_row(&mut h, "distance from the CG, m", &|a| {
        num(v.axle(a).cg_distance_m)
    });
    axle_row(&mut h, "stiffness, N/m", &|a| {
        num(v.axle(a).stiffness_n_per_m)
    });
    axle_row(&mut h, "damping, N·s/m", &|a| {
        num(v.axle(a).damping_ns_per_m)
    });
    axle_row(
        &mut h,
        "damping ratio (eq. 7)",
        &|a| num(v.damping_ratio(a)),
    );
    axle_row(&mut h, "ride frequency, Hz", &|a| {
        num(v.ride_frequency_hz(a))
    });
    axle_row(&mut h, "static load, N", &|a| num(v.static_load_n(a)));
    axle_row(&mut h, "wheel radius, m", &|a| {
        num(v.axle(a).wheel_radius_m)
    });
    h.push_str("</table>\n");
    let _ = writeln!(
        h,
        "<p>Sprung mass {} kg, pitch inertia {} kg·m², wheelbase {} m, CG height {} m, seat {} m ahead of the CG. Run: {} km/h for {} s at a {} s step.</p>",
        num(v.mass_kg),
        num(v.pitch_inertia_kg_m2),
        num(v.wheelbase_m()),
        num(v.cg_height_m),
        num(v.seat_x_m),
        num(s.run.speed_kmh),
        num(s.run.duration_s),
        num(s.run.timestep_s)
    );
    h.push_str("<p>Road:</p><ul>");
    if s.obstacles.is_empty() {
        h.push_str("<li>flat (free vibration from the initial state)</li>");
    }
    for o in &s.obstacles {
        let _ = write!(h, "<li>{}</li>", esc(&describe(o)));
    }
    h.push_str("</ul>\n");

    // 2. Modes.
    section(&mut h, 1);
    h.push_str("<table><tr><th>mode</th><th>undamped, Hz</th><th>damped, Hz</th><th>damping ratio</th><th>oscillation centre (node), m from the CG</th><th>Y/Θ, m</th></tr>\n");
    for m in &r.modes {
        let kind = m.kind.name();
        let node = if m.node_x_m.is_finite() {
            format!(
                "{} ({})",
                num(m.node_x_m),
                if m.node_x_m >= 0.0 { "ahead" } else { "behind" }
            )
        } else {
            "∞ (pure heave)".into()
        };
        let _ = writeln!(
            h,
            "<tr><td>{kind}</td><td>{}</td><td>{}</td><td>{}</td><td>{node}</td><td>{}</td></tr>",
            num(m.frequency_hz),
            num(m.damped_frequency_hz),
            num(m.damping_ratio),
            num(m.amplitude_ratio_m)
        );
    }
    h.push_str("</table>\n<p>A mode whose oscillation centre lies inside the wheelbase is a pitch mode, outside it a bounce mode. The drawing shows the body line at both extremes of each mode (scaled), the axles, and the node.</p>\n");
    let fig = plot::png_bytes(
        (1200, 420),
        &ModeShapesFigure {
            vehicle: v,
            modes: &r.modes,
        },
    )?;
    let _ = writeln!(
        h,
        "<figure>{}<figcaption>Mode shapes.</figcaption></figure>",
        img(&fig, "mode shapes")
    );

    // 3. Criteria.
    section(&mut h, 2);
    h.push_str("<h3>From the modes and the vehicle</h3>\n");
    criteria_table(&mut h, &r.criteria);
    h.push_str("<h3>From the time response (linear model, scene input)</h3>\n");
    criteria_table(&mut h, &r.time_criteria);
    h.push_str(&time_criteria::explanation_html(
        &r.scene,
        &r.comparison.linear,
        r.comparison.engine.rear_input_start_s,
    ));

    // 4. Road input.
    section(&mut h, 3);
    let c = &r.comparison;
    let fig = plot::png_bytes(
        (1200, 420),
        &RoadInputFigure {
            t_s: &c.envelope_inputs.t_s,
            front_m: &c.envelope_inputs.front_m,
            rear_m: &c.envelope_inputs.rear_m,
            title: "Road input at the wheel centres",
        },
    )?;
    let _ = writeln!(h, "<figure>{}<figcaption>The input the linear model sees: pulses as prescribed, geometric obstacles as the wheel-centre envelope.</figcaption></figure>", img(&fig, "road input"));

    // 5. Response.
    section(&mut h, 4);
    let fig = plot::png_bytes(
        (1200, 800),
        &CompareFigure {
            comparison: c,
            title: &s.name,
        },
    )?;
    let _ = writeln!(h, "<figure>{}<figcaption>Heave and pitch: the Rapier engine model beside the linear model (fed the road envelope, and fed the engine's measured wheel paths).</figcaption></figure>", img(&fig, "engine beside linear"));
    let m = &c.metrics;
    h.push_str("<table><tr><th></th><th>engine</th><th>linear (envelope)</th><th>linear (measured paths)</th></tr>\n");
    let summary_row =
        |h: &mut String, name: &str, f: &dyn Fn(&crate::compare::ModelSummary) -> String| {
            let _ = writeln!(
                h,
                "<tr><td>{name}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
                f(&m.engine),
                f(&m.linear),
                f(&m.linear_measured)
            );
        };
    summary_row(&mut h, "peak heave, m", &|s| num(s.peak_heave_m));
    summary_row(&mut h, "peak pitch, deg", &|s| {
        num(s.peak_pitch_rad.to_degrees())
    });
    summary_row(&mut h, "settle time (2 %), s", &|s| {
        s.settle_time_s.map_or("unsettled".into(), num)
    });
    h.push_str("</table>\n");
    let _ = writeln!(
        h,
        "<p>NRMSE of the linear model against the engine: heave {:.2} %, pitch {:.2} % (envelope input); {:.2} %, {:.2} % (measured wheel paths).</p>",
        m.nrmse_heave * 100.0,
        m.nrmse_pitch * 100.0,
        m.nrmse_heave_measured * 100.0,
        m.nrmse_pitch_measured * 100.0
    );

    // 6. FRF.
    section(&mut h, 5);
    match &r.frf {
        Some(f) => {
            let freq = f.frequencies_hz();
            let hn = notches_hz(&freq, &f.heave_gain());
            let pn = notches_hz(&freq, &f.pitch_gain_rad_per_m());
            let fig = plot::png_bytes(
                (1200, 900),
                &FrfFigure {
                    frf: f,
                    heave_notches_hz: &hn,
                    pitch_notches_hz: &pn,
                    title: &format!(
                        "Frequency response at {} km/h (rear input {:.3} s behind the front)",
                        num(s.run.speed_kmh),
                        f.delay_s
                    ),
                },
            )?;
            let _ = writeln!(h, "<figure>{}<figcaption>Gains per metre of road height. Red lines: notches, where the wheelbase delay cancels heave (f = (k + ½)·V/L) or pitch (f = k·V/L).</figcaption></figure>", img(&fig, "frequency response"));
            let list = |n: &[f64]| {
                n.iter()
                    .map(|f| format!("{f:.2}"))
                    .collect::<Vec<_>>()
                    .join(", ")
            };
            let _ = writeln!(
                h,
                "<p>Heave notches: {} Hz. Pitch notches: {} Hz. V/L = {:.3} Hz.</p>",
                list(&hn),
                list(&pn),
                1.0 / f.delay_s
            );
        }
        None => h.push_str(
            "<p>Not computed: the scene speed is 0, so there is no wheelbase delay to apply.</p>\n",
        ),
    }

    // 7. Comfort.
    section(&mut h, 6);
    match &r.comfort {
        Some(cr) => {
            let road = cr.scene.road();
            let s_max = (cr.scene.run.speed_m_s() * cr.scene.run.duration_s).min(60.0);
            let road_s: Vec<f64> = (0..=6000).map(|i| s_max * i as f64 / 6000.0).collect();
            let road_h: Vec<f64> = road_s.iter().map(|&x| road.height_m(x)).collect();
            let modes_hz: Vec<f64> = r.modes.iter().map(|m| m.frequency_hz).collect();
            let k = &cr.comfort;
            let fig = plot::png_bytes(
                (1200, 1000),
                &ComfortFigure {
                    road_s_m: &road_s,
                    road_h_m: &road_h,
                    t_s: &cr.t_s,
                    seat_m_s2: &cr.seat_m_s2,
                    weighted_m_s2: &cr.weighted_m_s2,
                    aw_m_s2: k.aw_m_s2,
                    mode_hz: &modes_hz,
                    title: &cr.scene.name,
                },
            )?;
            let _ = writeln!(
                h,
                "<p>The car at {} km/h over an ISO 8608 class {} road (seed {}, G<sub>d</sub>(n₀) = {:.0}·10⁻⁶ m³), seat {} m ahead of the CG, linear model with the wheel-centre envelope, {} s at {} s; the first {} s (road taper, filter start-up) are left out.</p>",
                num(s.run.speed_kmh),
                class_letter(r.options.road_class_k),
                r.options.road_seed,
                crate::road::random::class_gd_n0_m3(r.options.road_class_k) * 1e6,
                num(v.seat_x_m),
                num(cr.scene.run.duration_s),
                COMFORT_TIMESTEP_S,
                COMFORT_SKIP_S
            );
            h.push_str("<table><tr><th>measure</th><th>value</th></tr>\n");
            let _ = writeln!(
                h,
                "<tr><td>weighted RMS a<sub>w</sub> (W<sub>k</sub>)</td><td>{:.3} m/s²</td></tr>",
                k.aw_m_s2
            );
            let _ = writeln!(
                h,
                "<tr><td>unweighted RMS</td><td>{:.3} m/s²</td></tr>",
                k.rms_unweighted_m_s2
            );
            let _ = writeln!(h, "<tr><td>vibration dose value VDV over {:.0} s</td><td>{:.3} m/s<sup>1.75</sup></td></tr>", k.duration_s, k.vdv_m_s1_75);
            let _ = writeln!(
                h,
                "<tr><td>peak |a<sub>w</sub>|</td><td>{:.3} m/s²</td></tr>",
                k.peak_m_s2
            );
            let _ = writeln!(
                h,
                "<tr><td>crest factor</td><td>{:.2}{}</td></tr>",
                k.crest_factor,
                if k.crest_factor > 9.0 {
                    " (> 9: judge by VDV, ISO 2631-1 §6.3)"
                } else {
                    " (≤ 9: a<sub>w</sub> is the measure, ISO 2631-1 §6.2)"
                }
            );
            let _ = writeln!(
                h,
                "<tr><td>comfort reaction (ISO 2631-1 Annex C)</td><td class=\"band\">{}</td></tr>",
                esc(&k.reactions.join(" / "))
            );
            h.push_str("</table>\n");
            h.push_str("<p class=\"note\">Caveat: the paper's 2-DOF model has no unsprung mass and lumps tyre and spring into one stiffness, so the damper passes the road's velocity straight to the body and nothing filters it above the wheel-hop frequency a real car has (~10–15 Hz). The seat-acceleration gain therefore keeps rising with frequency (see the FRF above), and a<sub>w</sub> here is an upper estimate; the tyre's geometric filtering (the wheel-centre envelope) is the only high-frequency filter.</p>\n");
            let _ = writeln!(h, "<figure>{}<figcaption>Top: the road under the front wheel. Middle: seat acceleration, unweighted and W<sub>k</sub>-weighted. Bottom: the W<sub>k</sub> weighting with the car's natural frequencies.</figcaption></figure>", img(&fig, "ride comfort"));
        }
        None => h.push_str("<p>Not computed: the scene speed is 0.</p>\n"),
    }

    // 8. Verdict.
    section(&mut h, 7);
    if m.linear_valid {
        h.push_str("<p class=\"verdict pass\">The linear model is valid for this scene: it agrees with the engine within the thresholds and the small-angle assumption holds.</p>\n");
    } else {
        h.push_str(
            "<p class=\"verdict fail\">The linear model is not valid for this scene:</p>\n<ul>",
        );
        const SHOWN: usize = 12;
        for reason in m.reasons.iter().take(SHOWN) {
            let _ = write!(h, "<li>{}</li>", esc(reason));
        }
        if m.reasons.len() > SHOWN {
            let _ = write!(h, "<li>… and {} more</li>", m.reasons.len() - SHOWN);
        }
        h.push_str("</ul>\n");
    }
    let _ = writeln!(
        h,
        "<p>Thresholds: NRMSE {:.1} %, largest pitch {:.1}°. Largest pitch in the engine {:.2}°; wheels airborne {:.3} s in all, at most {:.1} cm above the road.</p>",
        r.options.compare.nrmse_threshold * 100.0,
        r.options.compare.max_pitch_rad.to_degrees(),
        m.max_pitch_deg,
        m.lift_off_duration_s,
        m.max_lift_off_gap_m * 100.0
    );
    h.push_str("</body></html>\n");
    Ok(h)
}

/// Builds the report of `scene` and writes `dir/report.html` atomically (creating `dir`).
/// Returns the file's path.
pub fn write(scene: &Scene, options: &ReportOptions, dir: &Path) -> Result<PathBuf, ReportError> {
    std::fs::create_dir_all(dir).map_err(|error| WriteError {
        path: dir.to_path_buf(),
        error,
    })?;
    let report = build(scene, options)?;
    let html = to_html(&report)?;
    let path = dir.join("report.html");
    write_atomic(&path, |w| {
        use std::io::Write as _;
        w.write_all(html.as_bytes())
            .map_err(|e| ReportError::Write(w.error(e)))
    })?;
    Ok(path)
}

const CSS: &str = "body{font-family:'DejaVu Sans',Helvetica,Arial,sans-serif;max-width:1240px;margin:1.5em auto;padding:0 1em;color:#222;line-height:1.4}
h1{font-size:1.7em;border-bottom:2px solid #346;padding-bottom:.2em}
h2{font-size:1.3em;margin-top:1.8em;border-bottom:1px solid #ccc;color:#234}
h3{font-size:1.05em;color:#345}
nav a{margin-right:.8em;font-size:.9em}
table{border-collapse:collapse;margin:.6em 0;font-size:.9em}
th,td{border:1px solid #ccc;padding:.25em .6em;text-align:left;vertical-align:top}
th{background:#eef2f7}
td.pass{color:#0a6b2a;font-weight:bold}
td.fail{color:#b01818;font-weight:bold}
td.band{font-weight:bold}
figure{margin:1em 0}
figure img{max-width:100%;border:1px solid #ddd}
figcaption{font-size:.85em;color:#555}
p.verdict{font-weight:bold;font-size:1.1em}
p.verdict.pass{color:#0a6b2a}
p.verdict.fail{color:#b01818}
.meta{color:#666;font-size:.85em}\n.note{font-size:.9em;color:#553;background:#fbf8ec;border-left:3px solid #d9c56b;padding:.4em .7em}";
