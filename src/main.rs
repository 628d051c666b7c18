use clap::Parser;

fn main() -> std::process::ExitCode {
    let cli = grasp_viz::cli::Cli::parse();
    match grasp_viz::cli::run(cli) {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            std::process::ExitCode::FAILURE
        }
    }
}
