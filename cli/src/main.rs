//! orca-opt: the command line of the optimiser — simulate a scenario, optimise dampers,
//! replicate the paper's study, benchmark the algorithms, export the bundled FMU. Errors
//! print their cause chain and exit with a documented code; a panic never reaches the user.

mod commands;

use clap::{Parser, Subcommand};
use std::path::PathBuf;
use std::process::ExitCode;

/// Exit codes (also in the README).
pub mod exit {
    /// The run failed (a simulation diverged, an internal error).
    pub const FAILURE: u8 = 1;
    /// Bad arguments: unknown scenario, variable or output names, bounds, budgets, files.
    pub const USAGE: u8 = 2;
    /// The FMU cannot be used (not a zip, broken description, missing binary, GUID...).
    pub const FMU: u8 = 3;
    /// Output cannot be written (read-only folder, full disk).
    pub const OUTPUT: u8 = 4;
    /// Interrupted (Ctrl-C) after writing the results so far; `--resume` continues.
    pub const INTERRUPTED: u8 = 130;
    /// Standard output's reader closed the pipe (as a tool stopped by SIGPIPE: 128 + 13).
    pub const CLOSED_PIPE: u8 = 141;
}

pub use orca_optimiser::error::{InterruptedError, OutputError, UsageError};

#[derive(Parser)]
#[command(
    name = "orca-opt",
    version,
    about = "Pareto-optimal damper setups for the ORCA T1 rally car (or any FMI 2.0 or 3.0 Co-Simulation FMU)"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
    /// Largest total size an FMU may unpack to [bytes] [default: 1073741824, 1 GiB]; an
    /// archive over it (or with an entry expanding over 200-fold, or over 10,000 entries) is
    /// refused before anything is written, exit 3.
    #[arg(long, global = true, value_name = "BYTES")]
    max_unpacked: Option<u64>,
    /// Largest input file read whole [bytes] [default: 268435456, 256 MiB]: problem and fit
    /// files, logs, parameter sets (.ssv), design files, checkpoints, and the FMU's damper
    /// tables, click maps and road files; a file over it, or one that is not a regular file
    /// (a folder, a FIFO, /dev/zero), is refused before it is read, exit 2.
    #[arg(long, global = true, value_name = "BYTES")]
    max_input: Option<u64>,
}

#[derive(Subcommand)]
enum Command {
    /// Describe an FMU: model, FMI version, GUID, platforms, default experiment, variables.
    Info(commands::InfoArgs),
    /// Simulate one scenario and write the time series, plots and objectives.
    Simulate(commands::SimulateArgs),
    /// Print the built-in paper problem as a commented TOML problem file (a starting point
    /// for one's own: `optimise --problem` runs it to the same result).
    Problem(commands::ProblemArgs),
    /// Search for the Pareto-optimal designs of a problem.
    #[command(alias = "optimize")]
    Optimise(commands::OptimiseArgs),
    /// Replicate a published study.
    Study {
        #[command(subcommand)]
        which: StudyKind,
    },
    /// Measure the algorithms on test problems with known Pareto fronts.
    Benchmark(commands::BenchmarkArgs),
    /// Evaluate designs off their design point: sweeps (--vary) and Monte Carlo (--samples,
    /// --tolerance), each design against set0 at the same sample.
    Robustness(commands::RobustnessArgs),
    /// Morris screening of the criteria against the design variables, and their correlations.
    Sensitivity(commands::SensitivityArgs),
    /// Estimate model parameters from logged runs (bounded least squares), with 95 %
    /// intervals, correlations and a fragment for problem files.
    Fit(commands::FitArgs),
    /// Write designs as an SSP 1.0 archive (SystemStructure.ssd, the FMU, one .ssv parameter
    /// set per design) for other co-simulation tools.
    ExportSsp(commands::ExportSspArgs),
    /// Worker process of --isolate (internal).
    #[command(hide = true)]
    Worker {
        #[arg(long)]
        fmu: PathBuf,
        #[arg(long)]
        spec: PathBuf,
    },
    /// Write the bundled FMU: FMI 2.0 (OrcaRallyCar.fmu) and FMI 3.0 (OrcaRallyCar-fmi3.fmu),
    /// each with Model Exchange and Co-Simulation.
    ExportFmu {
        /// Where to write it (with --fmi both, the FMI 3.0 FMU goes beside it as
        /// NAME-fmi3.fmu).
        #[arg(long, default_value = "fmu/OrcaRallyCar.fmu")]
        out: PathBuf,
        /// Which standard: 2, 3 or both.
        #[arg(long, default_value = "both", value_parser = ["2", "3", "both"])]
        fmi: String,
        /// A library built for another platform, PLATFORM=FILE (win64, win32, linux64,
        /// linux32, darwin64, aarch64-linux, aarch64-darwin; repeatable): checked for its
        /// format, architecture and exactly the FMI 2.0 exports (Co-Simulation and Model
        /// Exchange), then put in binaries/PLATFORM/ of the FMI 2.0 FMU.
        #[arg(long = "add-binaries", value_name = "PLATFORM=FILE")]
        add_binaries: Vec<String>,
    },
}

#[derive(Subcommand)]
enum StudyKind {
    /// Maniowski 2014: hopa with 1-, 2- and 4-way dampers, wavy with 1- and 4-way.
    Paper(commands::StudyArgs),
    /// Calibrate the car's uncertain parameters against the paper's figures (nested: each
    /// candidate runs the paper's optimisations), then verify with the paper's settings.
    Calibrate(commands::CalibrateArgs),
}

fn fmu_code(f: &orca_optimiser::fmu::FmuError) -> u8 {
    match f {
        orca_optimiser::fmu::FmuError::UnknownVariable { .. } => exit::USAGE,
        orca_optimiser::fmu::FmuError::Call { .. } => exit::FAILURE,
        _ => exit::FMU,
    }
}

/// The documented exit code of an error: the marker types may sit anywhere in the chain,
/// as context layers (found by `downcast_ref`) or as sources (found by walking the chain).
pub(crate) fn exit_code(err: &anyhow::Error) -> u8 {
    if err.downcast_ref::<InterruptedError>().is_some() {
        return exit::INTERRUPTED;
    }
    marked(err)
        .or_else(|| err.chain().find_map(marked))
        .unwrap_or(exit::FAILURE)
}

/// An error, or a layer of one, that may be one of the markers.
trait Marker {
    fn find<T: std::error::Error + Send + Sync + 'static>(&self) -> Option<&T>;
}

impl Marker for anyhow::Error {
    fn find<T: std::error::Error + Send + Sync + 'static>(&self) -> Option<&T> {
        self.downcast_ref::<T>()
    }
}

impl Marker for dyn std::error::Error + 'static {
    fn find<T: std::error::Error + Send + Sync + 'static>(&self) -> Option<&T> {
        self.downcast_ref::<T>()
    }
}

/// The exit code of the first marker `e` is, in the order they decide: usage, output, the
/// FMU, a worker refused.
fn marked<E: Marker + ?Sized>(e: &E) -> Option<u8> {
    use orca_optimiser::fmu::FmuError;
    use orca_optimiser::isolate::WorkerRefused;
    if e.find::<UsageError>().is_some() {
        Some(exit::USAGE)
    } else if e.find::<OutputError>().is_some() {
        Some(exit::OUTPUT)
    } else if let Some(f) = e.find::<FmuError>() {
        Some(fmu_code(f))
    } else {
        e.find::<WorkerRefused>().map(|_| exit::FMU)
    }
}

/// Set when printing to standard output failed because its reader closed the pipe.
static STDOUT_CLOSED: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

/// `println!` panics when standard output is a closed pipe (SIGPIPE is ignored in Rust
/// programs, and must stay so: the isolated workers' pipes need EPIPE, not a signal). That
/// panic is not a bug: it is kept from printing a backtrace, and `main` exits with the
/// status of a tool stopped by SIGPIPE. Every other panic goes to the default hook.
fn quiet_on_closed_stdout() {
    let default = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        let message = info
            .payload()
            .downcast_ref::<String>()
            .map(String::as_str)
            .or_else(|| info.payload().downcast_ref::<&str>().copied())
            .unwrap_or("");
        if message.starts_with("failed printing to stdout") && message.contains("Broken pipe") {
            STDOUT_CLOSED.store(true, std::sync::atomic::Ordering::SeqCst);
        } else {
            default(info);
        }
    }));
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            let _ = e.print();
            return ExitCode::from(if e.use_stderr() { exit::USAGE } else { 0 });
        }
    };
    let _temp = commands::private_temp_folder();
    commands::handle_signals();
    if let Some(n) = cli.max_input {
        // SAFETY: set before any other thread starts; worker processes inherit it.
        unsafe { std::env::set_var(orca_optimiser::input::MAX_INPUT_VAR, n.to_string()) };
    }
    if let Some(n) = cli.max_unpacked {
        // SAFETY: set before any other thread starts; worker processes inherit it.
        unsafe { std::env::set_var("ORCA_MAX_UNPACKED", n.to_string()) };
    }
    quiet_on_closed_stdout();
    let result = std::panic::catch_unwind(|| match cli.command {
        Command::Info(a) => commands::info(a),
        Command::Simulate(a) => commands::simulate(a),
        Command::Optimise(a) => commands::optimise(a),
        Command::Problem(a) => commands::problem(a),
        Command::Study {
            which: StudyKind::Paper(a),
        } => commands::study_paper(a),
        Command::Study {
            which: StudyKind::Calibrate(a),
        } => commands::study_calibrate(a),
        Command::Benchmark(a) => commands::benchmark(a),
        Command::Sensitivity(a) => commands::sensitivity(a),
        Command::Robustness(a) => commands::robustness(&a),
        Command::Fit(a) => commands::fit(&a),
        Command::ExportSsp(a) => commands::export_ssp(&a),
        Command::ExportFmu {
            out,
            fmi,
            add_binaries,
        } => commands::export_fmu(&out, &fmi, &add_binaries),
        Command::Worker { fmu, spec } => commands::worker(&fmu, &spec),
    });
    match result {
        Ok(Ok(())) => ExitCode::SUCCESS,
        Ok(Err(err)) => {
            // Clipped: no message quotes a megabyte line of a hostile file.
            let clip = orca_optimiser::input::clip;
            eprintln!("error: {}", clip(&err.to_string()));
            for cause in err.chain().skip(1) {
                eprintln!("  caused by: {}", clip(&cause.to_string()));
            }
            ExitCode::from(exit_code(&err))
        }
        Err(_) if STDOUT_CLOSED.load(std::sync::atomic::Ordering::SeqCst) => {
            // The reader of standard output went away (`orca-opt info | head -2`): exit as a
            // command-line tool killed by SIGPIPE does, quietly, once the run's folders are
            // cleaned up by the unwinding.
            ExitCode::from(exit::CLOSED_PIPE)
        }
        Err(_) => {
            eprintln!("error: internal error (a bug in orca-opt); please report it with the command line used");
            ExitCode::from(exit::FAILURE)
        }
    }
}
