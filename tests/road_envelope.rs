//! The wheel-centre envelope (src/road/envelope.rs): closed forms for the log, steps, a
//! bridged pothole, a ramp's slope and crests; a brute-force check for every kind; the
//! slope against finite differences; the scene's road inputs with several obstacles.

#[macro_use]
mod common;

use halfcar::linear::response::road_inputs;
use halfcar::road::envelope::Envelope;
use halfcar::road::Shape;
use halfcar::Scene;
use std::path::Path;

const R_WHEEL: f64 = 0.29; // the scenes' default wheel radius, m

fn env(shapes: &[Shape]) -> Envelope {
    Envelope::new(shapes, R_WHEEL).unwrap()
}

fn sag(r: f64, d: f64) -> f64 {
    r - (r * r - d * d).sqrt()
}

/// Brute force, independent of the implementation's grid and refinement: the maximum over
/// surface points sampled every `du` (plus the exact breakpoints, both sides of a jump, and
/// vertical walls as dense columns of points) of height − sag. For a log, the full circle is
/// sampled by angle. Its own error at a smooth contact is ≤ g''·du²/8 with g'' ≲ 1/r + |h''|
/// (≲ 1e-9 m at du = 1e-5 m), and exact at corners.
fn brute(shapes: &[Shape], r: f64, x: f64) -> f64 {
    let du = 1e-5;
    let mut best = f64::NEG_INFINITY;
    let profile = |u: f64| -> f64 {
        shapes
            .iter()
            .filter(|s| !matches!(s, Shape::Circle { .. }))
            .map(|s| s.height_m(u))
            .sum()
    };
    let n = (2.0 * r / du) as usize;
    for i in 0..=n {
        let u = x - r + 2.0 * r * i as f64 / n as f64;
        best = best.max(profile(u) - sag(r, x - u));
    }
    best = best.max(profile(x));
    for s in shapes {
        let (a, b) = s.extent_s_m();
        match *s {
            Shape::Circle {
                centre_s_m,
                radius_m,
            } => {
                for i in 0..200_000 {
                    let phi = std::f64::consts::TAU * i as f64 / 200_000.0;
                    let (px, py) = (
                        centre_s_m + radius_m * phi.cos(),
                        radius_m + radius_m * phi.sin(),
                    );
                    if (x - px).abs() <= r {
                        best = best.max(py - sag(r, x - px));
                    }
                }
            }
            _ => {
                for u in [a, b] {
                    if (x - u).abs() <= r {
                        // A vertical wall: every height between the two sides.
                        let lo = profile(u - 1e-9).min(profile(u + 1e-9)).min(profile(u));
                        let hi = profile(u - 1e-9).max(profile(u + 1e-9)).max(profile(u));
                        for j in 0..=1000 {
                            let h = lo + (hi - lo) * j as f64 / 1000.0;
                            best = best.max(h - sag(r, x - u));
                        }
                    }
                }
            }
        }
    }
    best
}

fn check_against_brute(shapes: &[Shape], from: f64, to: f64, samples: usize, tol: f64) {
    let e = env(shapes);
    let mut worst = 0.0f64;
    for i in 0..=samples {
        let x = from + (to - from) * i as f64 / samples as f64;
        let d = (e.rise_m(x) - brute(shapes, R_WHEEL, x)).abs();
        worst = worst.max(d);
    }
    assert!(worst < tol, "{shapes:?}: worst {worst:e}");
}

#[test]
fn log_matches_closed_form_rise_2r_over_width_4_sqrt_rr() {
    // Closed form: the centre stays r + R from the log's centre (c, R) while touching it:
    // rise = R + sqrt((r+R)² − (x−c)²) − r, which is 0 at |x − c| = 2·sqrt(rR).
    let big_r = 0.2; // the 40 cm log
    let c = 2.2;
    let e = env(&[Shape::Circle {
        centre_s_m: c,
        radius_m: big_r,
    }]);
    let half = 2.0 * (R_WHEEL * big_r).sqrt();
    assert!((e.rise_m(c) - 2.0 * big_r).abs() < 1e-15);
    for i in 0..=1000 {
        let x = c - 0.6 + 1.2 * i as f64 / 1000.0;
        let dx = x - c;
        let exact = if dx.abs() <= half {
            big_r + ((R_WHEEL + big_r).powi(2) - dx * dx).sqrt() - R_WHEEL
        } else {
            0.0
        };
        assert!((e.rise_m(x) - exact.max(0.0)).abs() < 1e-14, "x {x}");
    }
    // Width 4·sqrt(rR): the first departure is at c − 2 sqrt(rR).
    let first = e.first_departure_s_m(0.0, 3.0).unwrap();
    assert!((first - (c - half)).abs() < 1e-9, "{first} vs {}", c - half);
    // The kink at first touch: the slope jumps from 0 to 2 sqrt(rR)/(r − R).
    let just_after = e.support(c - half + 1e-9).slope;
    let expected = half / (R_WHEEL - big_r);
    assert!(
        (just_after - expected).abs() / expected < 1e-6,
        "{just_after} vs {expected}"
    );
    assert_eq!(e.support(c - half - 1e-9).slope, 0.0);
}

#[test]
fn log_larger_than_the_wheel_is_a_wall_rise_jumps_at_first_touch() {
    // r < R: a wheel on the ground meets the log below its equator, where its face leans
    // over the wheel; moving forward it cannot follow that face, so its centre jumps onto
    // the upper arc of radius r + R: the rise jumps from 0 to 2(R − r) at |x − c| = 2 sqrt(rR),
    // then follows R + sqrt((r+R)² − (x−c)²) − r to 2R.
    let (c, big_r, r) = (1.0, 0.4, 0.1);
    let e = Envelope::new(
        &[Shape::Circle {
            centre_s_m: c,
            radius_m: big_r,
        }],
        r,
    )
    .unwrap();
    let half = 2.0 * (r * big_r).sqrt();
    let first = e.first_departure_s_m(0.0, 2.0).unwrap();
    assert!((first - (c - half)).abs() < 1e-9, "{first}");
    assert_eq!(e.rise_m(c - half - 1e-9), 0.0);
    assert!((e.rise_m(c - half + 1e-9) - 2.0 * (big_r - r)).abs() < 1e-6);
    assert!((e.rise_m(c) - 2.0 * big_r).abs() < 1e-15);
    let x = c - 0.1;
    let exact = big_r + ((r + big_r).powi(2) - 0.01).sqrt() - r;
    assert!((e.rise_m(x) - exact).abs() < 1e-15);
}

#[test]
fn flat_step_up_matches_closed_form_riding_on_the_corner() {
    // Step of H < r at a: the wheel touches the corner (a, H) when a − x = sqrt(r² − (r−H)²),
    // then its centre circles the corner: rise = H − sag(a − x); level H from x = a on.
    let (a, h) = (1.0, 0.1);
    let e = env(&[Shape::Step {
        start_s_m: a,
        height_m: h,
    }]);
    let touch = (R_WHEEL * R_WHEEL - (R_WHEEL - h).powi(2)).sqrt();
    for i in 0..=2000 {
        let x = 0.5 + i as f64 / 2000.0;
        let exact = if x >= a {
            h
        } else if a - x <= touch {
            h - sag(R_WHEEL, a - x)
        } else {
            0.0
        };
        assert!(
            (e.rise_m(x) - exact).abs() < 1e-14,
            "x {x}: {} vs {exact}",
            e.rise_m(x)
        );
    }
    assert!((e.first_departure_s_m(0.0, 2.0).unwrap() - (a - touch)).abs() < 1e-9);
    // Kink at first touch: slope touch/(r − H).
    let s = e.support(a - touch + 1e-9).slope;
    assert!((s - touch / (R_WHEEL - h)).abs() < 1e-5, "{s}");
    assert_eq!(e.support(a + 0.5).slope, 0.0);
}

#[test]
fn flat_step_down_rolls_off_the_corner() {
    // Down by D < r: the centre circles the corner (a, 0) until it lands, at
    // x − a = sqrt(r² − (r − D)²).
    let (a, d) = (1.0, 0.08);
    let e = env(&[Shape::Step {
        start_s_m: a,
        height_m: -d,
    }]);
    let land = (R_WHEEL * R_WHEEL - (R_WHEEL - d).powi(2)).sqrt();
    for i in 0..=2000 {
        let x = 0.8 + 0.6 * i as f64 / 2000.0;
        let exact = if x <= a {
            0.0
        } else if x - a <= land {
            -sag(R_WHEEL, x - a)
        } else {
            -d
        };
        assert!((e.rise_m(x) - exact).abs() < 1e-14, "x {x}");
    }
}

#[test]
fn pothole_is_bridged_on_its_rims_when_short_and_entered_when_long() {
    // Short and deep: the wheel rests on both rims; at the middle the rise is −sag(ℓ/2).
    let (a, l) = (1.0, 0.3);
    let shapes = [Shape::Pothole {
        start_s_m: a,
        depth_m: 0.2,
        length_m: l,
    }];
    let e = env(&shapes);
    assert!((e.rise_m(a + l / 2.0) + sag(R_WHEEL, l / 2.0)).abs() < 1e-14);
    check_against_brute(&shapes, 0.6, 1.7, 120, 1e-9);
    // Long and shallow: the wheel reaches the bottom, rise −depth, exactly.
    let shapes = [Shape::Pothole {
        start_s_m: a,
        depth_m: 0.05,
        length_m: 2.0,
    }];
    let e = env(&shapes);
    assert_eq!(e.rise_m(a + 1.0), -0.05);
    // Climbing out it rides on the far rim: rise = −sag(a + ℓ − x) once above the bottom.
    let x = a + 2.0 - 0.05;
    assert!((e.rise_m(x) + sag(R_WHEEL, 0.05)).abs() < 1e-14);
    check_against_brute(&shapes, 0.6, 3.4, 120, 1e-9);
}

#[test]
fn ramp_has_the_slope_offset_and_rides_its_crest() {
    // On the incline (slope m) far from its ends the centre is r above the line, measured
    // perpendicular: rise = m(x − a) + r(sqrt(1 + m²) − 1).
    let (a, h, l) = (1.0, 0.3, 3.0);
    let m = h / l;
    let shapes = [Shape::Ramp {
        start_s_m: a,
        height_m: h,
        length_m: l,
    }];
    let e = env(&shapes);
    for x in [1.5, 2.0, 2.5, 3.0, 3.5] {
        let exact = m * (x - a) + R_WHEEL * ((1.0 + m * m).sqrt() - 1.0);
        assert!((e.rise_m(x) - exact).abs() < 1e-12, "x {x}");
        assert!((e.support(x).slope - m).abs() < 1e-6);
    }
    // Over the crest (a + l, h) the wheel rides the corner from where its perpendicular
    // contact reaches it (x = a + l − r·sin α) to straight above it: rise = h − sag(a + l − x);
    // then the flat top, rise h.
    let sin_a = m / (1.0 + m * m).sqrt();
    for d in [0.5 * R_WHEEL * sin_a, 0.01, 0.001] {
        let x = a + l - d;
        assert!((e.rise_m(x) - (h - sag(R_WHEEL, d))).abs() < 1e-14, "d {d}");
    }
    assert_eq!(e.rise_m(a + l + 0.01), h);
    check_against_brute(&shapes, 0.5, 4.5, 120, 1e-9);
}

#[test]
fn bump_crest_is_its_height_and_brute_force_agrees() {
    // Haversine bump, 5 cm over 1 m: at its crest the wheel stands on the top (symmetry and
    // a convex crest), rise = H; elsewhere the brute force is the reference.
    let shapes = [Shape::Haversine {
        start_s_m: 1.0,
        height_m: 0.05,
        length_m: 1.0,
    }];
    let e = env(&shapes);
    assert!((e.rise_m(1.5) - 0.05).abs() < 1e-14);
    check_against_brute(&shapes, 0.6, 2.4, 150, 2e-9);
    // On the flanks the centre stands r above the slope, higher than the surface below it
    // (by about r·m²/2 ≈ 3.6 mm at the steepest slope m = πH/L), and never below it.
    assert!(e.rise_m(1.25) > shapes[0].height_m(1.25) + 1e-3);
    for i in 0..=100 {
        let x = 1.0 + i as f64 / 100.0;
        assert!(e.rise_m(x) >= shapes[0].height_m(x) - 1e-15);
    }
}

#[test]
fn washboard_bridges_short_waves_and_follows_long_ones() {
    // Short waves (λ = 0.2 m < 2r): at a crest the rise is 2A; midway between two crests the
    // wheel rests on both, near their tops (the crests' curvature 4π²A/λ² ≈ 30/m is far
    // sharper than the wheel's 1/r): rise a little above 2A − sag(λ/2), below 2A.
    let (a, amp, lambda) = (1.0, 0.03, 0.2);
    let shapes = [Shape::Washboard {
        start_s_m: a,
        amplitude_m: amp,
        wavelength_m: lambda,
        count: 6,
    }];
    let e = env(&shapes);
    let crest = a + 2.5 * lambda;
    assert!((e.rise_m(crest) - 2.0 * amp).abs() < 1e-13);
    let mid = a + 3.0 * lambda;
    // Contact just off each crest where the slopes match: to second order the rise exceeds
    // 2A − sag(λ/2) by s'²/(2κ) ≈ 2.3e-3 m (s' = sag slope at λ/2 ≈ 0.37, κ = 4π²A/λ² ≈ 30/m);
    // higher-order terms are ~15 % of that.
    let bridged = 2.0 * amp - sag(R_WHEEL, lambda / 2.0);
    let excess = e.rise_m(mid) - bridged;
    assert!(excess > 1.5e-3 && excess < 3e-3, "excess {excess}");
    assert!(e.rise_m(mid) > 0.0, "the trough (0) is not reached");
    check_against_brute(&shapes, 0.6, 2.6, 150, 2e-9);
    // Long waves (λ = 3 m): the wheel reaches the troughs and the rise follows the surface
    // within the wheel's filtering.
    let shapes = [Shape::Washboard {
        start_s_m: a,
        amplitude_m: amp,
        wavelength_m: 3.0,
        count: 2,
    }];
    let e = env(&shapes);
    assert!(e.rise_m(a + 3.0).abs() < 1e-6);
    check_against_brute(&shapes, 0.6, 7.4, 100, 2e-9);
}

#[test]
fn slope_is_the_derivative_of_the_rise() {
    // The input rate is V·slope; it must be the derivative of the rise (central differences,
    // error ~ δ²·E''' ≲ 1e-7 at δ = 1e-5 m away from kinks).
    let shapes = [
        Shape::Circle {
            centre_s_m: 1.0,
            radius_m: 0.2,
        },
        Shape::Haversine {
            start_s_m: 3.0,
            height_m: 0.05,
            length_m: 1.0,
        },
        Shape::Ramp {
            start_s_m: 5.0,
            height_m: 0.1,
            length_m: 1.0,
        },
        Shape::Step {
            start_s_m: 7.0,
            height_m: 0.05,
        },
    ];
    let e = env(&shapes);
    let d = 1e-5;
    let mut checked = 0;
    for i in 0..=800 {
        let x = 0.5 + 7.0 * i as f64 / 800.0;
        let (a, b) = (e.support(x - d), e.support(x + d));
        // skip kinks: where the support point jumps
        if (a.slope - b.slope).abs() > 1e-2 {
            continue;
        }
        let fd = (b.rise_m - a.rise_m) / (2.0 * d);
        assert!(
            (fd - e.support(x).slope).abs() < 1e-5 * (1.0 + fd.abs()),
            "x {x}: {fd} vs {}",
            e.support(x).slope
        );
        checked += 1;
    }
    assert!(checked > 700);
}

/// The paper's car with a 0.35 m rear wheel (so each axle has its own envelope) over
/// `obstacles` at `speed_kmh`, 4 s at 1 ms.
fn scene(obstacles: &str, speed_kmh: f64) -> Scene {
    let text = format!(
        "{}wheel_radius_m = 0.35\n[run]\nspeed_kmh = {speed_kmh}\nduration_s = 4.0\n\
         timestep_s = 0.001\n{obstacles}\n",
        paper_car!("envelope test", "")
    );
    Scene::from_toml_str(&text, Path::new("test.toml")).unwrap()
}

#[test]
fn scene_with_several_obstacles_gives_each_envelope_per_axle_radius() {
    let s = scene(
        r#"
[[obstacle]]
kind = "log"
at_m = 2.0
diameter_m = 0.4
[[obstacle]]
kind = "bump"
at_m = 5.0
height_m = 0.05
length_m = 1.0
[[obstacle]]
kind = "pothole"
at_m = 8.0
depth_m = 0.2
length_m = 0.5
[[obstacle]]
kind = "step"
at_m = 11.0
height_m = 0.06
[[obstacle]]
kind = "pulse"
amplitude_m = 0.02
omega_rad_s = 30.0
start_s = 3.5
rear_lag_s = 0.1
"#,
        18.0,
    );
    let u = road_inputs(&s).unwrap();
    let v = s.run().speed_m_s();
    let wb = s.vehicle().wheelbase_m();
    let shapes = s.geometric_shapes();
    assert_eq!(shapes.len(), 4, "the pulse is not rolled over");
    // Each axle sees the road through its own wheel radius, the rear wheelbase/V later.
    let front = Envelope::new(&shapes, 0.29).unwrap();
    let rear = Envelope::new(&shapes, 0.35).unwrap();
    let pulse = |t: f64, start: f64| {
        let tau = t - start;
        if (0.0..=std::f64::consts::PI / 30.0).contains(&tau) {
            0.02 * (30.0 * tau).sin()
        } else {
            0.0
        }
    };
    for k in 0..u.len() {
        let t = u.t_s[k];
        let ef = front.support(v * t);
        let er = rear.support(v * t - wb);
        assert_eq!(u.front_m[k], ef.rise_m + pulse(t, 3.5));
        assert_eq!(u.rear_m[k], er.rise_m + pulse(t, 3.6));
        if !(3.5..=3.5 + std::f64::consts::PI / 30.0).contains(&t) {
            assert_eq!(u.front_rate_m_s[k], v * ef.slope);
        }
    }
    // Each obstacle shows up separately, with its own closed-form extreme. The front wheel
    // is sampled every 5 mm of track (5 m/s, 1 ms); near the log's and the bump's crests
    // the rise is smooth with curvature ≲ 1/(r + R) ≈ 2/m, so sampling misses the peak by
    // ≤ 2·(2.5 mm)²/2 ≈ 6e-6 m: allow 1e-4.
    let at = |s_m: f64| ((s_m / v) / 0.001).round() as usize;
    // log: 2R
    assert!((peak_near(&u.front_m, at(2.2), 30) - 0.4).abs() < 1e-4);
    // bump crest: its height
    assert!((peak_near(&u.front_m, at(5.5), 30) - 0.05).abs() < 1e-4);
    // Pothole (ℓ = 0.5 m < 2r, deeper than sag(ℓ/2) = 0.143 m): bridged on both rims, the
    // lowest rise −sag(ℓ/2) at its middle s = 8.25 m, which is a sample (k = 1650).
    let dip = u.front_m[at(7.5)..at(9.0)]
        .iter()
        .copied()
        .fold(f64::INFINITY, f64::min);
    assert!((dip + sag(0.29, 0.25)).abs() < 1e-9, "{dip}");
    // Past the step: its height.
    assert!((u.front_m[u.len() - 1] - 0.06).abs() < 1e-15);
    // The rear wheel (r = 0.35) first touches the log at s = 2.2 − 2·sqrt(0.35·0.2); its
    // contact starts at s = −wheelbase at t = 0.
    let onset = s.rear_input_onset_s().unwrap();
    let expected = (2.2 - 2.0 * (0.35f64 * 0.2).sqrt() + wb) / v;
    assert!((onset - expected).abs() < 1e-9, "{onset} vs {expected}");
}

fn peak_near(y: &[f64], k: usize, half: usize) -> f64 {
    y[k - half..k + half]
        .iter()
        .copied()
        .fold(f64::NEG_INFINITY, f64::max)
}

#[test]
fn a_log_on_a_bump_is_the_higher_surface() {
    // Two overlapping obstacles: the road is the union of the profile and the log, so the
    // envelope is the max of the two envelopes, everywhere.
    let shapes = [
        Shape::Haversine {
            start_s_m: 1.0,
            height_m: 0.1,
            length_m: 2.0,
        },
        Shape::Circle {
            centre_s_m: 2.5,
            radius_m: 0.1,
        },
    ];
    let both = env(&shapes);
    let bump = env(&shapes[..1]);
    let log = env(&shapes[1..]);
    for i in 0..=400 {
        let x = 0.5 + 3.0 * i as f64 / 400.0;
        assert_eq!(both.rise_m(x), bump.rise_m(x).max(log.rise_m(x)));
    }
    check_against_brute(&shapes, 0.5, 3.5, 100, 2e-9);
}

#[test]
fn zero_speed_scene_stands_still_and_bad_radius_is_an_error() {
    let s = scene(
        "[[obstacle]]\nkind = \"step\"\nat_m = 0.1\nheight_m = 0.05\n",
        0.0,
    );
    let u = road_inputs(&s).unwrap();
    // The front wheel stands 0.1 m before a 5 cm step: within reach of its 0.29 m radius, so
    // it rests on the corner, constant in time.
    let exact = 0.05 - sag(0.29, 0.1);
    assert!(u.front_m.iter().all(|&y| (y - exact).abs() < 1e-15));
    assert!(u.front_rate_m_s.iter().all(|&r| r == 0.0));
    assert!(u.rear_m.iter().all(|&y| y == 0.0));
    assert!(Envelope::new(&[], 0.0).is_err());
    assert!(Envelope::new(&[], f64::NAN).is_err());
}

/// Kilometres of constant road are skipped, not scanned: after a step up and a step down
/// (their heights cancel, so the rise is 0 again) a log 4 km on is found where it is, the
/// wheel touching it 2·sqrt(rR) before its centre; the scan once took 7e6 steps of r/512
/// to get there.
#[test]
fn a_log_kilometres_past_cancelling_steps_is_found_where_it_is() {
    let (c, big_r) = (4000.0, 0.2);
    let e = env(&[
        Shape::Step {
            start_s_m: 1.0,
            height_m: 0.05,
        },
        Shape::Step {
            start_s_m: 2.0,
            height_m: -0.05,
        },
        Shape::Circle {
            centre_s_m: c,
            radius_m: big_r,
        },
    ]);
    assert_eq!(e.rise_m(3.0), 0.0, "the steps cancel");
    let first = e.first_departure_s_m(3.0, 5000.0).unwrap();
    let touch = c - 2.0 * (R_WHEEL * big_r).sqrt();
    // To the bisection's 1e-12 of the position.
    assert!((first - touch).abs() < 2e-12 * c, "{first} vs {touch}");
}

/// A measured profile that begins with 10 km of zeros departs where the same profile
/// without them, starting 10 km on, does (to the 1e-12 relative bisection): the zeros are a
/// constant stretch, skipped, where the scan once stepped through 1.8e7 steps of r/512.
#[test]
fn a_profile_after_kilometres_of_zeros_departs_where_its_shape_begins() {
    let (dx, zeros) = (0.01, 1_000_000);
    let shape: Vec<f64> = (0..50).map(|j| 0.002 * (j as f64 * 0.3).sin()).collect();
    let padded: Vec<f64> = std::iter::repeat_n(0.0, zeros)
        .chain(shape.iter().copied())
        .collect();
    let far = env(&[Shape::Samples {
        start_s_m: 0.0,
        dx_m: dx,
        heights: padded.into(),
    }]);
    let start = dx * zeros as f64;
    let near = env(&[Shape::Samples {
        start_s_m: start,
        dx_m: dx,
        heights: shape.into(),
    }]);
    let a = far.first_departure_s_m(-1.0, 2.0 * start).unwrap();
    let b = near.first_departure_s_m(-1.0, 2.0 * start).unwrap();
    assert!(a > start - R_WHEEL && (a - b).abs() < 1e-7, "{a} vs {b}");
}
