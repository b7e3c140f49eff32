//! Peak resident memory of an hour of `halfcar` at 1 kHz (3.6 million steps): `run`,
//! `run --csv`, `compare`, `compare --csv` and `linear --csv`, the CSVs written to /dev/null
//! (streamed as a file would be). Not a timing benchmark: it prints each command's peak RSS
//! beside the same command on a 1-minute run, the memory a process of this binary needs
//! anyway. `cargo bench --bench memory` (a few minutes: each hour-long command runs once).

#[path = "../tests/common/mod.rs"]
mod common;

fn scene(dir: &std::path::Path, duration_s: f64) -> std::path::PathBuf {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/scenes/gentle-bump.toml"
    ))
    .expect("the shipped scene");
    let text = text.replacen("duration_s = 3.0", &format!("duration_s = {duration_s}"), 1);
    let path = dir.join(format!("bump-{duration_s}s.toml"));
    std::fs::write(&path, text).expect("a temporary scene");
    path
}

#[cfg(target_os = "linux")]
fn main() {
    // `cargo bench` passes `--bench`; any other argument filters the commands by name.
    let filter: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| !a.starts_with("--"))
        .collect();
    let dir = tempfile::tempdir().expect("a temporary directory");
    let (minute, hour) = (scene(dir.path(), 60.0), scene(dir.path(), 3600.0));
    let commands: [&[&str]; 5] = [
        &["run"],
        &["run", "--csv", "/dev/null"],
        &["compare"],
        &["compare", "--csv", "/dev/null"],
        &["linear", "--csv", "/dev/null"],
    ];
    println!(
        "{:<28} {:>14} {:>14}",
        "command (gentle bump, 1 kHz)", "1 min, MiB", "1 h, MiB"
    );
    for args in commands {
        let name = args.join(" ");
        if !filter.is_empty() && !filter.iter().any(|f| name.contains(f.as_str())) {
            continue;
        }
        let rss = |scene: &std::path::Path| {
            let mut full = vec![args[0], scene.to_str().expect("a UTF-8 path")];
            full.extend_from_slice(&args[1..]);
            let (ok, kib) = common::peak_rss_kib(&full);
            assert!(ok, "halfcar {full:?} failed");
            kib as f64 / 1024.0
        };
        println!("{name:<28} {:>14.1} {:>14.1}", rss(&minute), rss(&hour));
    }
}

#[cfg(not(target_os = "linux"))]
fn main() {
    eprintln!("peak RSS is read with wait4, on Linux only");
}
