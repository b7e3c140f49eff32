//! The `halfcar` command line: parse, call the library, print. No physics here.

mod cli;

fn main() {
    std::process::exit(cli::run());
}
