//! Criteria from the time response: peak pitch, time to the first peak and settling time,
//! set against the paper's citations.
//!
//! The paper (§3.2) quotes Samant et al. (2016, its ref. \[16\]): "in racing cars the
//! suspension must absorb oscillations around 0.2 to 0.5 seconds after receiving an
//! excitation force". Read as 2 % settling, this cannot be met by any car the paper's other
//! citation allows (Gillespie: ζ = 0.3–0.4) at its ride frequencies (~2 Hz): the envelope of
//! a mode decays as e^(−ζωt), so 2 % settling takes −ln 0.02/(ζω) = 3.9/(0.35·2π·2 Hz) ≈
//! 0.9 s. The time from the excitation to the response's first peak is of the order of a
//! quarter to half a damped period, 0.1–0.3 s at 2 Hz: that is what the 0.2–0.5 s fits. Both
//! are reported; only the first-peak reading can pass.
//!
//! Both readings are measured on the linear model's step response in the classic sense: the
//! car released from rest at a heave of [`STEP_M`] (the same as the response to a step load
//! on the body), whose first peak comes near π/ω_d; and the scene's own response is reported
//! beside them: a sharp pulse such as the paper's 36 ms trunk input
//! peaks as soon as the pulse ends, which says nothing about the suspension's absorption.

use crate::criteria::Criterion;
use crate::linear::response::{simulate, LinearResponse, WheelInputs};
use crate::linear::Mode;
use crate::scene::InitialState;
use crate::scene::Scene;
use crate::series::{input_onset_s, peak_signed, settle_time_s};
use crate::vehicle::Vehicle;
use std::fmt::Write as _;

/// Samant et al. (2016) as the paper quotes it.
pub const SAMANT: &str =
    "Samant et al. (2016), paper ref. [16], quoted in §3.2: \"absorb oscillations around 0.2 to 0.5 seconds\"";
/// The linear model's own limit.
pub const SMALL_ANGLE: &str = "small-angle assumption of the linear model (sin θ ≈ θ within 0.5 % up to 10°); the compare verdict's default";
/// Samant's band, s.
pub const SAMANT_BAND_S: (f64, f64) = (0.2, 0.5);
/// Largest pitch for the small-angle assumption, deg.
pub const MAX_PITCH_DEG: f64 = 10.0;
/// Heave from which the car is released for the step response, m (the model is linear: the
/// times do not depend on it).
pub const STEP_M: f64 = 0.01;
/// Timestep of the step response, s.
pub const STEP_TIMESTEP_S: f64 = 1e-3;
/// Duration of the step response, s.
pub const STEP_DURATION_S: f64 = 4.0;

/// The time to the first heave peak (the overshoot through equilibrium) and the 2 % settling
/// time of the linear model released at rest from a heave of [`STEP_M`] on a flat road, s.
/// Settling is to within 2 % of the largest heave and of the largest pitch.
pub fn step_times_s(vehicle: &Vehicle) -> (Option<f64>, Option<f64>) {
    let n = (STEP_DURATION_S / STEP_TIMESTEP_S).round() as usize + 1;
    let inputs = WheelInputs::from_heights(STEP_TIMESTEP_S, vec![0.0; n], vec![0.0; n]);
    let initial = InitialState {
        heave_m: STEP_M,
        ..InitialState::default()
    };
    let Ok(r) = simulate(vehicle, &inputs, &initial, STEP_TIMESTEP_S) else {
        return (None, None);
    };
    let first = first_peak_s(&r.t_s, &r.heave_m, 0.0);
    (first, settle_time_s(&r.t_s, &r.heave_m, &r.pitch_rad, 0.0))
}

/// A first peak must reach this share of the largest |heave| (skips numerical ripples).
pub const FIRST_PEAK_SHARE: f64 = 0.1;

/// When the response is first excited, s: 0 for an initial disturbance, else the onset of
/// the front wheel's input (or the rear's, if earlier).
pub fn excitation_s(scene: &Scene, r: &LinearResponse) -> f64 {
    if !scene.initial.is_rest() {
        return 0.0;
    }
    let front = input_onset_s(&r.t_s, &r.front_input_m, 1e-9);
    let rear = input_onset_s(&r.t_s, &r.rear_input_m, 1e-9);
    match (front, rear) {
        (Some(a), Some(b)) => a.min(b),
        (Some(a), None) | (None, Some(a)) => a,
        (None, None) => 0.0,
    }
}

/// The first local extremum of `values` after `from_s` whose magnitude reaches
/// [`FIRST_PEAK_SHARE`] of the largest: its time, s.
pub fn first_peak_s(t_s: &[f64], values: &[f64], from_s: f64) -> Option<f64> {
    let limit = FIRST_PEAK_SHARE * peak_signed(values).abs();
    (1..values.len().saturating_sub(1)).find_map(|k| {
        let extremum = (values[k] - values[k - 1]) * (values[k + 1] - values[k]) <= 0.0
            && values[k] != values[k - 1];
        (t_s[k] >= from_s && extremum && values[k].abs() >= limit && limit > 0.0).then_some(t_s[k])
    })
}

/// The time-response criteria of the linear model's response `r` to `scene`, whose rear
/// wheel's input begins at `rear_onset_s` ([`Scene::rear_input_onset_s`]).
pub fn evaluate(scene: &Scene, r: &LinearResponse, rear_onset_s: f64) -> Vec<Criterion> {
    let (lo, hi) = SAMANT_BAND_S;
    let start = excitation_s(scene, r);
    let mut out = vec![Criterion::new(
        "linear model's peak pitch within the small-angle limit",
        peak_signed(&r.pitch_rad).abs().to_degrees(),
        None,
        Some(MAX_PITCH_DEG),
        "deg",
        SMALL_ANGLE,
    )];
    let (step_first, step_settle) = step_times_s(&scene.vehicle);
    out.push(Criterion::new(
        "step response (released from a heave): time to the first heave peak in 0.2–0.5 s (Samant, as first peak)",
        step_first.unwrap_or(f64::NAN),
        Some(lo),
        Some(hi),
        "s",
        SAMANT,
    ));
    out.push(Criterion::new(
        "step response (released from a heave): 2 % settling time in 0.2–0.5 s (Samant, as settling)",
        step_settle.unwrap_or(f64::NAN),
        Some(lo),
        Some(hi),
        "s",
        SAMANT,
    ));
    let first = first_peak_s(&r.t_s, &r.heave_m, start).map_or(f64::NAN, |t| t - start);
    out.push(Criterion::new(
        "scene response: time from the excitation to the first heave peak in 0.2–0.5 s",
        first,
        Some(lo),
        Some(hi),
        "s",
        SAMANT,
    ));
    let from = if scene.initial.is_rest() {
        rear_onset_s
    } else {
        0.0
    };
    let settle = settle_time_s(&r.t_s, &r.heave_m, &r.pitch_rad, from).unwrap_or(f64::NAN);
    out.push(Criterion::new(
        "scene response: 2 % settling time after the last input in 0.2–0.5 s",
        settle,
        Some(lo),
        Some(hi),
        "s",
        SAMANT,
    ));
    out
}

/// The explanation under the table: which reading the citation fits, with the modal
/// estimate of the 2 % settling time.
pub fn explanation_html(
    scene: &Scene,
    r: &LinearResponse,
    rear_onset_s: f64,
    modes: &[Mode],
) -> String {
    let mut h = String::new();
    h.push_str("<p>Samant's 0.2–0.5 s is tested two ways. <b>As 2 % settling</b>: a mode's envelope decays as e<sup>−ζωt</sup>, so settling to 2 % takes −ln 0.02/(ζω<sub>n</sub>) =");
    // Samant's figure is about the body: the wheel-hop modes of a car with tyres are left out.
    let modes: Vec<&Mode> = modes.iter().filter(|m| m.kind.is_body()).collect();
    let estimates: Vec<String> = modes
        .iter()
        .map(|m| {
            let zeta = m.damping_ratio;
            format!(
                " {:.2} s for the {:.2} Hz mode (ζ = {:.3})",
                3.912 / (zeta * m.omega_rad_s),
                m.frequency_hz,
                zeta
            )
        })
        .collect();
    h.push_str(&estimates.join(","));
    let (step_first, step_settle) = step_times_s(&scene.vehicle);
    let fmt = |t: Option<f64>| t.map_or("— (none)".to_string(), |t| format!("{t:.3} s"));
    let start = excitation_s(scene, r);
    let first = first_peak_s(&r.t_s, &r.heave_m, start).map(|t| t - start);
    let (lo, hi) = SAMANT_BAND_S;
    let within = |t: Option<f64>| t.is_some_and(|t| t >= lo && t <= hi);
    let verdict = |t: Option<f64>| if within(t) { "met" } else { "not met" };
    let fits = match (within(step_first), within(step_settle)) {
        (true, false) => "The citation fits the time to the first peak, not settling.",
        (false, true) => "Here the citation fits settling, not the time to the first peak.",
        (true, true) => "Both readings are met by this car.",
        (false, false) => "Neither reading is met by this car.",
    };
    let _ = writeln!(
        h,
        "; on the step response it is {} ({}). <b>As the time to the first peak</b> it is {}: released from a heave, the body first overshoots equilibrium at {} (the classic peak time π/ω<sub>d</sub> is {}). <b>{fits}</b> The scene's own response peaks {} after its excitation and settles (2 %) {} after its last input; a sharp pulse peaks as soon as it ends, so these say more about the input than about the suspension.</p>",
        fmt(step_settle),
        verdict(step_settle),
        verdict(step_first),
        fmt(step_first),
        modes
            .iter()
            .map(|m| format!("{:.3} s at {:.2} Hz damped", 0.5 / m.damped_frequency_hz, m.damped_frequency_hz))
            .collect::<Vec<_>>()
            .join(", "),
        fmt(first),
        fmt(settle_time_s(&r.t_s, &r.heave_m, &r.pitch_rad, if scene.initial.is_rest() { rear_onset_s } else { 0.0 }))
    );
    h
}
