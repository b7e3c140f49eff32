//! ISO 8608 random roads (src/road/random.rs): PSD level and slope against the class, RMS
//! reproducible for a seed, and the `random` obstacle through the scene file to both models.
//!
//! Reference: ISO 8608:2016 §5 and Table 1: G_d(n) = G_d(n₀)(n/n₀)^−2, n₀ = 0.1 cycles/m,
//! G_d(n₀) = 16·4^(k−1)·10⁻⁶ m³ (A: 16, B: 64, C: 256 … ×10⁻⁶ m³).

#[macro_use]
mod common;

use common::halfcar;
use halfcar::road::random::{self, class_psd_m3, fft_in_place};
use halfcar::road::Shape;
use halfcar::scene::Obstacle;
use halfcar::Scene;
use std::path::Path;

/// One-sided periodogram of the whole periodic road: P(n_i) = 2|X_i|²·dx/N at n_i = i/L.
fn periodogram(p: &random::RandomProfile) -> Vec<(f64, f64)> {
    let n = p.heights_m.len() - 1; // the last sample repeats the first
    let mut re = p.heights_m[..n].to_vec();
    let mut im = vec![0.0; n];
    fft_in_place(&mut re, &mut im, false);
    let length = n as f64 * p.dx_m;
    (1..n / 2)
        .map(|i| {
            let power = (re[i] * re[i] + im[i] * im[i]) * p.dx_m / n as f64;
            (i as f64 / length, 2.0 * power)
        })
        .collect()
}

#[test]
fn class_values_follow_iso_8608_table_1() {
    assert!((random::class_gd_n0_m3(1) - 16e-6).abs() < 1e-18);
    assert!((random::class_gd_n0_m3(3) - 256e-6).abs() < 1e-18);
    assert!((random::class_gd_n0_m3(8) - 262_144e-6).abs() < 1e-15);
}

#[test]
fn psd_slope_and_level_match_the_class_within_10_percent_from_0_05_to_2_cycles_per_m() {
    // Estimated independently of the generator's amplitudes: the sampled heights' own FFT.
    // Error budget: the generator puts exactly G_d(n_i) at each harmonic, so the periodogram
    // differs from the class only by round-off (~1e-12) and by interpolation, of which there
    // is none at the harmonics; 10 % is a loose bound, not the expected error.
    for (class_k, seed) in [(3u8, 7u64), (5, 123)] {
        let p = random::generate(class_k, 400.0, seed);
        let points: Vec<(f64, f64)> = periodogram(&p)
            .into_iter()
            .filter(|(n, _)| (0.05..=2.0).contains(n))
            .collect();
        assert!(points.len() > 500);
        // Octave-band averages of P / G_d.
        let mut lo = 0.05;
        while lo < 2.0 {
            let hi = (lo * 2.0f64).min(2.0);
            let band: Vec<f64> = points
                .iter()
                .filter(|(n, _)| *n >= lo && *n < hi)
                .map(|(n, g)| g / class_psd_m3(class_k, *n))
                .collect();
            let mean = band.iter().sum::<f64>() / band.len() as f64;
            println!("class {class_k}: {lo:.3}–{hi:.3} cycles/m: P/G_d = {mean:.6}");
            assert!((mean - 1.0).abs() < 0.10, "band {lo}–{hi}: {mean}");
            lo = hi;
        }
        // Least-squares line in log–log: slope −2 and level G_d(n₀) within 10 %.
        let xs: Vec<f64> = points.iter().map(|(n, _)| (n / 0.1).log10()).collect();
        let ys: Vec<f64> = points.iter().map(|(_, g)| g.log10()).collect();
        let m = xs.len() as f64;
        let (mx, my) = (xs.iter().sum::<f64>() / m, ys.iter().sum::<f64>() / m);
        let sxy: f64 = xs.iter().zip(&ys).map(|(x, y)| (x - mx) * (y - my)).sum();
        let sxx: f64 = xs.iter().map(|x| (x - mx).powi(2)).sum();
        let slope = sxy / sxx;
        let level = 10f64.powf(my - slope * mx);
        let gd0 = random::class_gd_n0_m3(class_k);
        println!(
            "class {class_k}: slope {slope:.5} (−2), G_d(n0) {level:.4e} vs {gd0:.4e} ({:+.4} %)",
            (level / gd0 - 1.0) * 100.0
        );
        assert!((slope / -2.0 - 1.0).abs() < 0.10, "slope {slope}");
        assert!((level / gd0 - 1.0).abs() < 0.10, "level {level} vs {gd0}");
    }
}

fn rms(x: &[f64]) -> f64 {
    (x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64).sqrt()
}

#[test]
fn rms_is_reproducible_for_a_seed_and_matches_the_class_integral() {
    let a = random::generate(3, 200.0, 42);
    let b = random::generate(3, 200.0, 42);
    let c = random::generate(3, 200.0, 43);
    assert_eq!(a, b, "same seed, same road");
    assert_ne!(a.heights_m, c.heights_m, "another seed, another road");
    let n = a.heights_m.len() - 1;
    let (ra, rc) = (rms(&a.heights_m[..n]), rms(&c.heights_m[..n]));
    // σ² = ∫ G_d dn = G_d(n₀) n₀² (1/a − 1/b). The harmonics at i/L sample the integral by
    // the midpoint rule, each over [n_i − Δn/2, n_i + Δn/2], so a = n_lo − Δn/2 and
    // b = n_hi + Δn/2; the midpoint rule's error on n^−2 is dominated by the first cell,
    // (Δn/n_lo)²/4 ≈ 2.8 % of its share, about 1.3 % of the total for L = 200 m (n_lo = 3/L).
    // Tolerance 3 %.
    let (lo, hi) = a.band_cycles_per_m;
    let dn = 1.0 / 200.0;
    let integral =
        random::class_gd_n0_m3(3) * 0.01 * (1.0 / (lo - dn / 2.0) - 1.0 / (hi + dn / 2.0));
    println!(
        "rms {ra:.6} m (seed 42), {rc:.6} m (seed 43), class integral {:.6} m",
        integral.sqrt()
    );
    assert!((ra * ra / a.variance_m2 - 1.0).abs() < 1e-9, "Parseval");
    assert!(
        (ra * ra / integral - 1.0).abs() < 0.03,
        "variance {} vs {integral}",
        ra * ra
    );
    assert!(
        (ra / rc - 1.0).abs() < 1e-9,
        "deterministic amplitudes: every seed has the class RMS"
    );
}

#[test]
fn the_road_shape_is_the_tapered_profile_and_starts_and_ends_level() {
    let p = random::generate(4, 50.0, 9);
    let shape = Obstacle::Random {
        at_m: 5.0,
        length_m: 50.0,
        class_k: 4,
        seed: 9,
    }
    .shape(5.0)
    .unwrap();
    let (a, b) = shape.extent_s_m();
    assert!(
        (a - 5.0).abs() < 1e-12 && (b - 55.0).abs() < 1e-9,
        "extent {a}..{b}"
    );
    assert_eq!(shape.height_m(5.0), 0.0);
    assert!(shape.height_m(55.0).abs() < 1e-12);
    assert_eq!(shape.height_m(4.0), 0.0);
    // Away from the tapers the shape is the profile, linear between samples.
    for j in [300usize, 1234, 4000] {
        let s = 5.0 + j as f64 * p.dx_m;
        assert!((shape.height_m(s) - p.heights_m[j]).abs() < 1e-12);
        let mid = 0.5 * (p.heights_m[j] + p.heights_m[j + 1]);
        assert!((shape.height_m(s + 0.5 * p.dx_m) - mid).abs() < 1e-12);
    }
}

const SCENE: &str = paper_car!(
    "random road",
    r#"[run]
speed_kmh = 20.0
duration_s = 3.0
timestep_s = 0.002
[[obstacle]]
kind = "random"
at_m = 1.0
length_m = 20.0
class = "C"
seed = 11
"#
);

#[test]
fn a_random_obstacle_reaches_the_linear_model_and_the_engine() {
    let scene = Scene::from_toml_str(SCENE, Path::new("random.toml")).unwrap();
    assert_eq!(
        scene.obstacles(),
        vec![Obstacle::Random {
            at_m: 1.0,
            length_m: 20.0,
            class_k: 3,
            seed: 11
        }]
    );
    let road = scene.road();
    assert!(matches!(road.shapes[0], Shape::Samples { .. }));
    let linear = halfcar::linear::response::respond(&scene).unwrap();
    let peak_front = linear
        .front_input_m
        .iter()
        .fold(0.0f64, |m, v| m.max(v.abs()));
    assert!(
        peak_front > 1e-3,
        "the envelope sees the road: {peak_front}"
    );
    let engine = halfcar::engine::run(&scene).unwrap();
    let peak_heave = engine.heave_m.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let linear_peak = linear.heave_m.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    println!("peak heave engine {peak_heave:.4} m, linear {linear_peak:.4} m");
    // On a class C road at 20 km/h both models move the body by the same order (a few cm);
    // a road hidden under the level cuboid would leave the engine at ~0.
    assert!(peak_heave > 0.3 * linear_peak && peak_heave < 3.0 * linear_peak);
}

#[test]
fn bad_random_obstacles_are_refused_with_the_key() {
    for (bad, key) in [
        ("class = \"C\"", "class = \"Z\""),
        ("seed = 11", "seed = -1"),
        ("length_m = 20.0", "length_m = -3.0"),
    ] {
        let text = SCENE.replace(bad, key);
        let e = Scene::from_toml_str(&text, Path::new("random.toml")).unwrap_err();
        let msg = e.to_string();
        let name = key.split(' ').next().unwrap();
        assert!(msg.contains(name), "{msg}");
    }
    let text = SCENE.replace("class = \"C\"\n", "");
    let msg = Scene::from_toml_str(&text, Path::new("random.toml"))
        .unwrap_err()
        .to_string();
    assert!(msg.contains("class"), "{msg}");
}

// ---- `profile`: a measured road from a CSV (src/road/profile.rs) ----

fn profile_scene(dir: &Path, csv: &str, obstacle: &str) -> std::path::PathBuf {
    std::fs::create_dir_all(dir.join("roads")).unwrap();
    std::fs::write(dir.join("roads/measured.csv"), csv).unwrap();
    let text = SCENE.replace(
        "kind = \"random\"\nat_m = 1.0\nlength_m = 20.0\nclass = \"C\"\nseed = 11\n",
        obstacle,
    );
    assert_ne!(text, SCENE);
    let path = dir.join("scene.toml");
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn a_profile_csv_is_read_relative_to_the_scene_and_becomes_the_road() {
    let dir = tempfile::tempdir().unwrap();
    let csv =
        "# measured with a level\nx_m,height_m\n0.0,0.0\n0.5,0.02\n1.0,0.05\n1.5,0.02\n2.0,0.0\n";
    let path = profile_scene(
        dir.path(),
        csv,
        "kind = \"profile\"\nat_m = 3.0\nfile = \"roads/measured.csv\"\n",
    );
    let scene = Scene::load(&path).unwrap();
    let Obstacle::Profile {
        at_m,
        dx_m,
        heights,
        ..
    } = &scene.obstacles()[0]
    else {
        panic!("{:?}", scene.obstacles()[0]);
    };
    assert_eq!(*at_m, 3.0);
    // 0.5 m rows resampled at 0.01 m: every row is a grid point.
    assert!((dx_m - 0.01).abs() < 1e-12 && heights.len() == 201);
    let road = scene.road();
    for (x, h) in [
        (0.0, 0.0),
        (0.5, 0.02),
        (1.0, 0.05),
        (1.25, 0.035),
        (2.0, 0.0),
    ] {
        assert!(
            (road.height_m(3.0 + x) - h).abs() < 1e-12,
            "at {x}: {}",
            road.height_m(3.0 + x)
        );
    }
    assert_eq!(road.height_m(2.9), 0.0);
    // Without at_m the file's x is the track position.
    let csv2 = "2.0,0.0\n2.5,0.01\n3.0,0.0\n";
    let path = profile_scene(
        dir.path(),
        csv2,
        "kind = \"profile\"\nfile = \"roads/measured.csv\"\n",
    );
    let road = Scene::load(&path).unwrap().road();
    assert!((road.height_m(2.5) - 0.01).abs() < 1e-12);
    // The linear model sees it through the envelope.
    let r = halfcar::linear::response::respond(&Scene::load(&path).unwrap()).unwrap();
    assert!(r.front_input_m.iter().any(|&h| h > 0.005));
}

#[test]
fn bad_profile_files_name_the_file_the_line_and_the_fault() {
    let dir = tempfile::tempdir().unwrap();
    let obstacle = "kind = \"profile\"\nfile = \"roads/measured.csv\"\n";
    for (csv, line, words) in [
        (
            "x_m,height_m\n0,0\n1,abc\n",
            Some(3),
            "height_m \"abc\" is not a number",
        ),
        ("0,0\n1,0.1\n0.5,0\n", Some(3), "does not increase"),
        ("0,0\n1,2,3\n", Some(2), "expected two fields"),
        ("0,0\n", None, "at least two rows"),
        ("0,0\n1,inf\n", Some(2), "not a finite number"),
    ] {
        let path = profile_scene(dir.path(), csv, obstacle);
        let msg = Scene::load(&path).unwrap_err().to_string();
        assert!(msg.contains("measured.csv"), "{msg}");
        assert!(msg.contains("obstacle.0.file"), "{msg}");
        assert!(msg.contains(words), "{msg}");
        if let Some(l) = line {
            assert!(msg.contains(&format!("line {l}")), "{msg}");
        }
        // The CLI exits 2 on it.
        let out = halfcar(&["modes", path.to_str().unwrap()]);
        assert_eq!(out.status.code(), Some(2), "{msg}");
    }
    let path = profile_scene(
        dir.path(),
        "0,0\n1,0\n",
        "kind = \"profile\"\nfile = \"roads/none.csv\"\n",
    );
    let msg = Scene::load(&path).unwrap_err().to_string();
    assert!(
        msg.contains("none.csv") && msg.contains("cannot read"),
        "{msg}"
    );
}
