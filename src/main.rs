//! `seafast`: see [`seafast::cli`].

fn main() -> std::process::ExitCode {
    seafast::cli::run()
}
