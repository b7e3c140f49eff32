//! `halfcar report SCENE --out DIR` on the paper's scene (the real binary): the file, its
//! sections, and every embedded image a valid PNG.

mod common;

use common::{files_in, halfcar, json, ok, scene_arg, stderr};

fn base64_decode(s: &str) -> Vec<u8> {
    let value = |c: u8| -> u32 {
        match c {
            b'A'..=b'Z' => (c - b'A') as u32,
            b'a'..=b'z' => (c - b'a') as u32 + 26,
            b'0'..=b'9' => (c - b'0') as u32 + 52,
            b'+' => 62,
            b'/' => 63,
            _ => panic!("not base64: {c}"),
        }
    };
    let bytes = s.as_bytes();
    assert_eq!(bytes.len() % 4, 0, "base64 length");
    let mut out = Vec::new();
    for q in bytes.chunks(4) {
        let pad = q.iter().filter(|&&c| c == b'=').count();
        let n = q.iter().take(4 - pad).fold(0u32, |n, &c| n << 6 | value(c)) << (6 * pad);
        let b = [(n >> 16) as u8, (n >> 8) as u8, n as u8];
        out.extend_from_slice(&b[..3 - pad]);
    }
    out
}

fn crc32(data: &[u8]) -> u32 {
    let mut crc = 0xFFFF_FFFFu32;
    for &b in data {
        crc ^= b as u32;
        for _ in 0..8 {
            crc = if crc & 1 != 0 {
                (crc >> 1) ^ 0xEDB8_8320
            } else {
                crc >> 1
            };
        }
    }
    !crc
}

/// Checks the PNG signature, that IHDR comes first with a sane size, that every chunk's CRC
/// is right, and that the file ends with IEND. Returns (width, height).
fn check_png(png: &[u8]) -> (u32, u32) {
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n", "PNG signature");
    let mut at = 8;
    let mut first = true;
    let mut size = (0, 0);
    let mut idat = 0;
    loop {
        let len = u32::from_be_bytes(png[at..at + 4].try_into().unwrap()) as usize;
        let kind = &png[at + 4..at + 8];
        let data = &png[at + 8..at + 8 + len];
        let crc = u32::from_be_bytes(png[at + 8 + len..at + 12 + len].try_into().unwrap());
        assert_eq!(crc, crc32(&png[at + 4..at + 8 + len]), "CRC of {kind:?}");
        if first {
            assert_eq!(kind, b"IHDR");
            assert_eq!(len, 13);
            let w = u32::from_be_bytes(data[0..4].try_into().unwrap());
            let h = u32::from_be_bytes(data[4..8].try_into().unwrap());
            assert!(w >= 400 && h >= 200 && w <= 4000 && h <= 4000, "{w}x{h}");
            size = (w, h);
            first = false;
        }
        if kind == b"IDAT" {
            idat += len;
        }
        at += 12 + len;
        if kind == b"IEND" {
            break;
        }
    }
    assert_eq!(at, png.len(), "nothing after IEND");
    assert!(idat > 1000, "image data present");
    size
}

#[test]
fn report_on_the_paper_scene_has_its_sections_and_valid_embedded_pngs() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("rep");
    ok(&halfcar(&[
        "report",
        &scene_arg("baja-paper.toml"),
        "--out",
        out.to_str().unwrap(),
        "--comfort-duration-s",
        "8",
    ]));
    let path = out.join("report.html");
    let html = std::fs::read_to_string(&path).unwrap();
    // Only the report is left in the directory (no temporary figure files).
    assert_eq!(files_in(&out), ["report.html"]);
    for (id, title) in halfcar::report::SECTIONS {
        assert!(
            html.contains(&format!("<h2 id=\"{id}\">{title}</h2>")),
            "section {id}"
        );
    }
    for needle in [
        "Baja UFMA half car",
        "2.0234",  // pitch mode, Hz (tests/modes.rs: 2.023)
        "2.7646",  // bounce mode, Hz (2.765)
        "Merling", // criteria sources
        "Samant",
        "The citation fits the time to the first peak, not settling.",
        "weighted RMS a<sub>w</sub>",
        "vibration dose value",
        "ISO 2631-1 Annex C",
        "The linear model is not valid for this scene",
    ] {
        assert!(html.contains(needle), "missing {needle:?}");
    }
    assert!(
        !html.contains("src=\"http") && !html.contains("src=\"file"),
        "self-contained"
    );
    let mut images = 0;
    for part in html.split("<img ").skip(1) {
        let src = part.split("src=\"").nth(1).expect("img has a src");
        let src = &src[..src.find('"').unwrap()];
        let data = src
            .strip_prefix("data:image/png;base64,")
            .unwrap_or_else(|| panic!("not an embedded PNG: {}", &src[..src.len().min(40)]));
        let (w, h) = check_png(&base64_decode(data));
        assert!(w > 0 && h > 0);
        images += 1;
    }
    // Mode shapes, road input, engine vs linear, FRF, comfort.
    assert_eq!(images, 5);
}

#[test]
fn base64_decoder_matches_rfc_4648_vectors() {
    // The encoder is checked against the same vectors in src/report/html.rs.
    for (input, expected) in [
        ("", ""),
        ("f", "Zg=="),
        ("fo", "Zm8="),
        ("foo", "Zm9v"),
        ("foob", "Zm9vYg=="),
        ("fooba", "Zm9vYmE="),
        ("foobar", "Zm9vYmFy"),
    ] {
        assert_eq!(base64_decode(expected), input.as_bytes());
    }
}

#[test]
fn report_usage_errors_exit_2() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().to_str().unwrap();
    let bad = halfcar(&[
        "report",
        &scene_arg("baja-paper.toml"),
        "--out",
        out,
        "--road-class",
        "Q",
    ]);
    assert_eq!(bad.status.code(), Some(2));
    assert!(stderr(&bad).contains("--road-class"));
    let missing = halfcar(&["report", "no-such-scene.toml", "--out", out]);
    assert_eq!(missing.status.code(), Some(2));
    assert!(!dir.path().join("report.html").exists());
}

/// The text of the section `id` of `html`: from its heading to the next.
fn section<'a>(html: &'a str, id: &str) -> &'a str {
    let start = html.find(&format!("<h2 id=\"{id}\">")).unwrap();
    let rest = &html[start + 4..];
    &rest[..rest.find("<h2 ").unwrap_or(rest.len())]
}

/// The words around the paper's numbers (`scenes/baja-paper.toml`): the prescribed 0.280 s lag
/// beside the road's wheelbase/V = 1.338 m / 5.556 m/s = 0.241 s wherever either is given; the
/// pulse as the engine meets it, a road spike 0.4 m high and V·π/ω = 0.2 m long; the linear
/// input named as it is; the ride class beside the graded frequency checks; and every pitch
/// line saying which model it is about.
#[test]
fn report_names_the_input_the_class_and_the_model_of_each_line() {
    let dir = tempfile::tempdir().unwrap();
    let scene = scene_arg("baja-paper.toml");
    let out = dir.path().to_str().unwrap();
    let run = halfcar(&["report", &scene, "--out", out, "--comfort-duration-s", "8"]);
    ok(&run);
    let html = std::fs::read_to_string(dir.path().join("report.html")).unwrap();
    let spike = "road spike 0.400 m high and 0.200 m long";
    for id in ["vehicle", "road-input"] {
        let s = section(&html, id);
        assert!(s.contains(spike), "{id}: {s}");
        assert!(s.contains("0.280 s") && s.contains("0.241 s"), "{id}: {s}");
    }
    let frf = section(&html, "frf");
    assert!(frf.contains("0.241 s") && frf.contains("0.280 s"), "{frf}");
    let response = section(&html, "response");
    assert!(response.contains("<th>linear (prescribed pulse)</th>"));
    // The note quotes the comparison's own NRMSE of heave.
    let c = json(&halfcar(&["compare", &scene, "--json"]));
    let nrmse = format!("{:.2} %", 100.0 * c["nrmse_heave"].as_f64().unwrap());
    assert!(
        response.contains(spike) && response.contains(&nrmse),
        "{nrmse}"
    );
    assert!(
        !html.contains("envelope)</th>"),
        "the pulse is not a road envelope"
    );
    let criteria = section(&html, "criteria");
    assert!(criteria.contains("ride class: <b>race</b>"));
    assert!(criteria.contains("ride class: <b>high-performance race</b>"));
    assert!(
        !criteria.contains("comfort band"),
        "no band graded on its own"
    );
    assert!(criteria.contains("linear model's peak pitch within the small-angle limit"));
    // The engine's figures as `halfcar compare` gives them, each line saying its model.
    let pitch_deg = c["max_pitch_deg"].as_f64().unwrap();
    let engine_pitch = format!("The engine (Rapier) pitches at most {pitch_deg:.2}°, beyond");
    assert!(criteria.contains(&engine_pitch), "{engine_pitch}");
    let verdict = section(&html, "verdict");
    assert!(verdict.contains(&format!(
        "<li>engine (Rapier): pitch {pitch_deg:.1}° &gt; 10.0°"
    )));
    assert!(verdict.contains(&format!(
        "<li>engine against the linear model (prescribed pulse): NRMSE of heave {:.1} %",
        100.0 * c["nrmse_heave"].as_f64().unwrap()
    )));
    let flight = c["reasons"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r.as_str().unwrap())
        .find(|r| r.starts_with("front wheel airborne 0.5"))
        .expect("the front wheel flies off the spike");
    assert!(verdict.contains(flight), "{flight}");
}
