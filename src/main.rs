use clap::Parser;

fn main() -> std::process::ExitCode {
    let cli = grasp_viz::commands::Cli::parse();
    match grasp_viz::commands::run(cli) {
        Ok(code) => std::process::ExitCode::from(code),
        Err(e) => {
            eprintln!("error: {e}");
            std::process::ExitCode::from(e.exit_code())
        }
    }
}
