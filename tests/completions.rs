//! `halfcar completions SHELL` prints a completion script that knows every subcommand and
//! flag (clap_complete); bash parses it.

use std::process::Command;

fn completions(shell: &str) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_halfcar"))
        .args(["completions", shell])
        .output()
        .unwrap()
}

#[test]
fn bash_zsh_and_fish_scripts_name_every_command() {
    for shell in ["bash", "zsh", "fish"] {
        let out = completions(shell);
        assert!(out.status.success(), "{shell}");
        let script = String::from_utf8(out.stdout).unwrap();
        for word in [
            "modes",
            "linear",
            "frf",
            "run",
            "compare",
            "sweep",
            "report",
            "completions",
            "record",
            "plot",
            "shard",
        ] {
            assert!(script.contains(word), "{shell} script lacks {word}");
        }
    }
}

#[test]
fn the_bash_script_parses_and_completes_subcommands() {
    let out = completions("bash");
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("halfcar.bash");
    std::fs::write(&path, &out.stdout).unwrap();
    let syntax = Command::new("bash").arg("-n").arg(&path).status().unwrap();
    assert!(syntax.success());
    // Complete `halfcar sw` the way bash does on Tab.
    let script = format!(
        "source '{}'; COMP_WORDS=(halfcar sw); COMP_CWORD=1; COMP_LINE='halfcar sw'; \
         COMP_POINT=${{#COMP_LINE}}; _halfcar halfcar sw halfcar; printf '%s\\n' \"${{COMPREPLY[@]}}\"",
        path.display()
    );
    let out = Command::new("bash").arg("-c").arg(script).output().unwrap();
    let words = String::from_utf8_lossy(&out.stdout);
    assert_eq!(
        words.trim(),
        "sweep",
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn an_unknown_shell_is_refused_with_the_choices() {
    let out = completions("tcsh");
    assert_eq!(out.status.code(), Some(2));
    let e = String::from_utf8_lossy(&out.stderr);
    assert!(
        e.contains("bash") && e.contains("zsh") && e.contains("fish"),
        "{e}"
    );
}
