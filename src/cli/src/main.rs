//! The `shimmy` command-line tool (see docs/cli.md and `shimmy help`).

fn main() {
    let argv: Vec<String> = std::env::args().skip(1).collect();
    let t0 = std::time::Instant::now();
    let now_ms = move || t0.elapsed().as_secs_f64() * 1e3;
    match shimmy_cli::run(&argv, &now_ms) {
        Ok(text) => println!("{}", text.trim_end()),
        Err(e) => {
            eprintln!("error: {e}");
            std::process::exit(2);
        }
    }
}
