//! ISO 2631-1 W_k weighting and comfort measures (src/comfort.rs).
//!
//! Reference factors: ISO 2631-1:1997 Table 3 (W_k column, given ×1000 to three
//! significant figures), the same values ISO 8041-1 tabulates at the exact band centres
//! 10^(n/10) Hz (it prints 0.4825 at 1 Hz, 1.054 at 6.31 Hz, 0.988 at 10 Hz, 0.0887 at
//! 100 Hz). Error budget for the 2 % bound: table rounding ≤ 0.5 unit in 418 (0.12 %)
//! to 0.5 in 132 (0.4 %); the analytic filter is the standard's own definition, so the rest
//! is margin.

use halfcar::comfort::{self, wk_gain};

/// ISO 2631-1 Table 3, W_k ×1000, one-third-octave bands 0.5–80 Hz (nominal centres).
const TABLE_WK_X1000: [f64; 23] = [
    418.0, 459.0, 477.0, 482.0, 484.0, 494.0, 531.0, 631.0, 804.0, 967.0, 1039.0, 1054.0, 1036.0,
    988.0, 902.0, 768.0, 636.0, 513.0, 405.0, 314.0, 246.0, 186.0, 132.0,
];

#[test]
fn wk_matches_the_tabulated_factors_within_2_percent_from_0_5_to_80_hz() {
    let bands = comfort::third_octave_hz();
    assert_eq!(bands.len(), TABLE_WK_X1000.len());
    let mut worst = 0.0f64;
    for ((f_exact, f_nominal), table) in bands.iter().zip(TABLE_WK_X1000) {
        // Both the nominal and the exact (10^(n/10) Hz) centre are checked; each must be
        // within 2 %.
        for (which, f) in [("nominal", *f_nominal), ("exact", *f_exact)] {
            let w = wk_gain(f);
            let err = (w * 1000.0 / table - 1.0).abs();
            println!(
                "{f_nominal:>6} Hz ({which} {f:.3} Hz): W_k {w:.4}, table {:.4}, error {:.3} %",
                table / 1000.0,
                err * 100.0
            );
            worst = worst.max(err);
            assert!(err < 0.02, "{f} Hz: W_k {w} vs table {table}/1000");
            // Table 3 is evaluated at the nominal centres: there the only error is its
            // rounding to three figures (at most 0.38 %, at 80 Hz), so 0.5 % holds.
            if which == "nominal" {
                assert!(
                    err < 0.005,
                    "{f} Hz: W_k {w} vs table {table}/1000 (nominal)"
                );
            }
        }
    }
    println!("worst error {:.3} %", worst * 100.0);
}

#[test]
fn wk_matches_the_iso_8041_points_at_exact_band_centres() {
    // ISO 8041-1 values at exact band centres; 100 Hz is outside the 0.5–80 Hz range checked
    // against Table 3 but checks the band-limiting low pass.
    for (f, table) in [
        (1.0, 0.4825),
        (10f64.powf(0.8), 1.054),
        (10.0, 0.988),
        (100.0, 0.0887),
    ] {
        let w = wk_gain(f);
        assert!((w / table - 1.0).abs() < 0.02, "{f} Hz: {w} vs {table}");
    }
}

#[test]
fn the_upward_step_halves_the_low_frequency_gain() {
    // A step written without its (f5/f6)^2 factor would give ~0.96 at 1 Hz, not ~0.48.
    assert!((wk_gain(1.0) - 0.4825).abs() < 0.005);
}

fn sine(f_hz: f64, amplitude: f64, dt: f64, duration_s: f64) -> Vec<f64> {
    let n = (duration_s / dt).round() as usize;
    (0..n)
        .map(|k| amplitude * (std::f64::consts::TAU * f_hz * k as f64 * dt).sin())
        .collect()
}

#[test]
fn time_domain_filter_gives_the_analytic_aw_of_a_sine() {
    // a_w of a steady sine is A/√2·|W_k(f)|. Budget: bilinear warping at 1 kHz away from
    // each stage's prewarp frequency (< 0.5 % up to 40 Hz), start-up transient excluded by
    // skipping 5 s (the 0.4 Hz high pass decays with τ ≈ 0.56 s), and an integer number of
    // periods (< 0.1 %). Tolerance 1 %.
    let dt = 1e-3;
    for f in [1.0, 2.0, 4.0, 6.3, 10.0, 20.0, 40.0] {
        let x = sine(f, 1.5, dt, 25.0);
        let (c, weighted) = comfort::evaluate(&x, dt, 5.0).unwrap();
        assert_eq!(weighted.len(), x.len());
        let expected = 1.5 / 2f64.sqrt() * wk_gain(f);
        let err = c.aw_m_s2 / expected - 1.0;
        println!(
            "{f} Hz: a_w {:.5} expected {expected:.5} ({:+.3} %)",
            c.aw_m_s2,
            err * 100.0
        );
        assert!(err.abs() < 0.01, "{f} Hz: a_w {} vs {expected}", c.aw_m_s2);
        // Crest factor of a sine √2, VDV = A_w·(3T/8)^¼ for a sine of amplitude A_w.
        assert!(
            (c.crest_factor - 2f64.sqrt()).abs() < 0.02,
            "crest {}",
            c.crest_factor
        );
        let aw_amp = 1.5 * wk_gain(f);
        let vdv = aw_amp * (3.0 * c.duration_s / 8.0).powf(0.25);
        assert!(
            (c.vdv_m_s1_75 / vdv - 1.0).abs() < 0.01,
            "VDV {} vs {vdv}",
            c.vdv_m_s1_75
        );
    }
}

#[test]
fn coarse_sampling_is_refused() {
    let x = vec![0.0; 100];
    assert!(matches!(
        comfort::weight_wk(&x, 0.01),
        Err(comfort::ComfortError::SampleRate { .. })
    ));
    assert!(comfort::weight_wk(&[f64::NAN, 0.0], 1e-3).is_err());
}

#[test]
fn annex_c_bands_overlap_as_the_standard_gives_them() {
    assert_eq!(comfort::reactions(0.2), vec!["not uncomfortable"]);
    assert_eq!(
        comfort::reactions(0.55),
        vec!["a little uncomfortable", "fairly uncomfortable"]
    );
    assert_eq!(
        comfort::reactions(0.9),
        vec!["fairly uncomfortable", "uncomfortable"]
    );
    assert_eq!(
        comfort::reactions(1.3),
        vec!["uncomfortable", "very uncomfortable"]
    );
    assert_eq!(
        comfort::reactions(2.2),
        vec!["very uncomfortable", "extremely uncomfortable"]
    );
    assert_eq!(comfort::reactions(3.0), vec!["extremely uncomfortable"]);
}
