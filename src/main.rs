//! The `rollrisk` binary: parse, run the subcommand, map the result to an exit code.
//!
//! Each subcommand is one function here: it checks the options clap cannot, calls
//! [`rollrisk::commands`] and returns the text for stdout; `main` prints it, or maps the
//! failure to its message on stderr and its exit code.

use std::io::Write;
use std::process::ExitCode;

use clap::Parser;
use rollrisk::cancel::CancelToken;
use rollrisk::cli::{
    Cli, Command, HydrostaticsArgs, KernelsArgs, MergeArgs, RunArgs, SimulateArgs,
};
use rollrisk::commands::run::progress::{PROGRESS_INTERVAL_ENV, Reporting, progress_interval_s};
use rollrisk::commands::run::scheduler::resolve_shard;
use rollrisk::commands::{
    CommandError, hydrostatics, kernels, merge, run, simulate, without_panic,
};
use rollrisk::config::study::StudyConfig;
use rollrisk::study::folder::Reuse;
use rollrisk::study::shard_cells;
use rollrisk::study::size::StudySize;

/// Exit codes: 0 success, 1 runtime failure, 2 usage or config error, 130 interrupted.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Exit {
    Success = 0,
    Failure = 1,
    Config = 2,
    Interrupted = 130,
}

/// How a subcommand failed.
enum Failed {
    /// With an error `main` reports.
    Command(CommandError),
    /// With its message already printed, and this exit code.
    Said(Exit),
}

impl From<CommandError> for Failed {
    fn from(e: CommandError) -> Self {
        Self::Command(e)
    }
}

/// What a subcommand gives: the text for stdout (`None`: nothing to print).
type Outcome = Result<Option<String>, Failed>;

/// A usage error (exit code 2) with the message `message`.
fn usage(message: String) -> Failed {
    Failed::Command(CommandError::Usage(message))
}

fn report(e: &CommandError) -> Exit {
    if let CommandError::Interrupted(message) = e {
        eprintln!("rollrisk: {message}; resume with: {}", resume_command());
        return Exit::Interrupted;
    }
    eprintln!("rollrisk: error: {e}");
    match e {
        CommandError::Config(_) | CommandError::Usage(_) => Exit::Config,
        _ => Exit::Failure,
    }
}

/// This invocation with `--resume` (added once): the command that continues an
/// interrupted study.
fn resume_command() -> String {
    let mut args: Vec<String> = std::env::args().collect();
    if let Some(first) = args.first_mut() {
        *first = "rollrisk".to_string();
    }
    if !args.iter().any(|a| a == "--resume") {
        args.push("--resume".to_string());
    }
    args.join(" ")
}

/// Install the Ctrl-C and SIGTERM handler of this invocation: the first request
/// cancels `cancel` (the command stops where it can, saying so); the second exits at
/// once with 130 after printing `rollrisk: second interrupt: stopped at once; {kept}`.
fn install_interrupt_handler(cancel: &CancelToken, first: &'static str, kept: String) {
    let token = cancel.clone();
    let installed = ctrlc::set_handler(move || {
        if token.cancel() >= 2 {
            eprintln!("rollrisk: second interrupt: stopped at once; {kept}");
            std::process::exit(Exit::Interrupted as i32);
        }
        eprintln!("rollrisk: interrupt: {first} (interrupt again to stop at once)");
    });
    if let Err(e) = installed {
        eprintln!(
            "rollrisk: warning: no Ctrl-C handler ({e}); an interrupt loses the work in progress"
        );
    }
}

/// Print to stdout; a closed pipe (e.g. `| head`) counts as success.
fn print_out(text: &str) -> Exit {
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Ok(()) => Exit::Success,
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Exit::Success,
        Err(e) => {
            eprintln!("rollrisk: error: stdout: {e}");
            Exit::Failure
        }
    }
}

/// `rollrisk simulate`.
fn simulate(SimulateArgs { run, out, quiet }: SimulateArgs) -> Outcome {
    // Ctrl-C and SIGTERM: stop at the next time step and write the run so far.
    let cancel = CancelToken::new();
    install_interrupt_handler(
        &cancel,
        "stopping at the next time step and writing the run so far",
        "nothing more is written".to_string(),
    );
    let setup_started = std::time::Instant::now();
    let prepared = simulate::prepare(&run)?;
    if cancel.is_cancelled() {
        eprintln!(
            "rollrisk: {}: interrupted during the set-up: nothing written",
            run.display()
        );
        return Err(Failed::Said(Exit::Interrupted));
    }
    for w in &prepared.ship.warnings {
        eprintln!("rollrisk: {w}");
    }
    let out = out.unwrap_or_else(|| {
        let stem = run
            .file_stem()
            .map_or_else(|| "run".into(), |s| s.to_os_string());
        std::path::Path::new("results").join(stem)
    });
    let setup_s = setup_started.elapsed().as_secs_f64();
    let started = std::time::Instant::now();
    let outcome =
        without_panic(|| simulate::execute_cancellable(&prepared, &cancel)).map_err(|message| {
            CommandError::Runtime(format!(
                "{}: the run stopped by an internal error: {message}",
                run.display()
            ))
        })?;
    let wall_s = started.elapsed().as_secs_f64();
    simulate::write_outputs(&prepared, &outcome, &out)?;
    if let rollrisk::dynamics::simulate::RunEnd::Interrupted { t_s } = outcome.end {
        eprintln!(
            "rollrisk: {}: interrupted at t = {t_s:.1} s of {:.0} s; wrote the run so far to {}/timeseries.parquet, summary.json (end \"interrupted\") and roll.svg",
            run.display(),
            prepared.config.duration_s,
            out.display()
        );
        return Err(Failed::Said(Exit::Interrupted));
    }
    if quiet {
        return Ok(None);
    }
    let s = &outcome.summary;
    let roll = s.roll.as_ref().map_or(String::new(), |r| {
        format!(", roll {:.2}° to {:.2}°", r.min_deg, r.max_deg)
    });
    Ok(Some(format!(
        "{}: {} at {:.0} s of ship time; integration {:.2} s wall time ({:.0} × real time), set-up {:.2} s ({:.0} × real time overall){roll}; wrote {}/timeseries.parquet, summary.json and roll.svg\n",
        s.manoeuvre,
        s.end,
        s.end_time_s,
        wall_s,
        s.end_time_s / wall_s.max(1e-9),
        setup_s,
        s.end_time_s / (wall_s + setup_s).max(1e-9),
        out.display()
    )))
}

/// The value of the environment variable `name` (lossily decoded).
fn env(name: &str) -> Option<String> {
    std::env::var_os(name).map(|v| v.to_string_lossy().into_owned())
}

/// `rollrisk run`.
fn run_study(args: RunArgs) -> Outcome {
    let RunArgs {
        study,
        out,
        threads,
        shard,
        resume,
        force,
        quiet,
        yes,
    } = args;
    if !(1..=1024).contains(&threads) {
        return Err(usage(format!(
            "--threads = {threads}: must be in [1, 1024]"
        )));
    }
    let shard = match shard.as_deref().map(|s| resolve_shard(s, env)) {
        None => (1, 1),
        Some(Ok(kn)) => kn,
        Some(Err(e)) => return Err(usage(e.to_string())),
    };
    let config = match study.as_deref() {
        Some(path) => StudyConfig::from_file(path),
        None => StudyConfig::embedded(),
    }
    .map_err(CommandError::Config)?;
    let out = out.unwrap_or_else(|| config.output.clone());
    let interval_s = progress_interval_s(env(PROGRESS_INTERVAL_ENV).as_deref()).map_err(usage)?;
    // The size of this invocation's runs, said before anything starts; beyond the limit
    // only with --yes.
    let runs = shard_cells(&config, shard.0, shard.1).len() as u64 * config.replicates;
    let size = StudySize::of(&config, runs);
    if size.needs_yes() && !yes {
        return Err(usage(
            size.refusal(&config.path.display().to_string(), threads),
        ));
    }
    if !quiet {
        eprintln!("run: {}", size.describe(threads));
    }
    // Ctrl-C and SIGTERM: finish the runs in progress, keep them, start no other.
    let cancel = CancelToken::new();
    install_interrupt_handler(
        &cancel,
        "finishing the runs in progress, starting no other",
        format!(
            "the finished runs are kept; resume with: {}",
            resume_command()
        ),
    );
    let reporting = Reporting {
        progress: !quiet,
        interval_s,
    };
    let how = (Reuse::from_flags(resume, force), threads);
    if shard.1 > 1 {
        let m = run::run_shard(&config, &out, shard, how, reporting, &cancel)?;
        return Ok((!quiet).then(|| format!(
            "run: shard {}/{}: {} runs done; wrote {}; merge the shard folders with: rollrisk merge DIR... --out DIR\n",
            m.shard,
            m.shards,
            m.runs_done,
            out.display()
        )));
    }
    let s = run::execute_study(&config, &out, how, reporting, &cancel)?;
    Ok((!quiet).then(|| format!(
        "run: {} runs in {} cells ({} capsized, {} diverged) in {:.1} s on {} threads; wrote {}/runs.parquet, cells.parquet, focusing.parquet, imo.parquet, the polar diagrams and study.json\n",
        s.runs,
        s.cells,
        s.capsized,
        s.diverged,
        s.wall_s,
        s.threads,
        out.display()
    )))
}

/// `rollrisk merge`.
fn merge_shards(MergeArgs { dirs, out }: MergeArgs) -> Outcome {
    let s = merge::merge(&dirs, &out, 1, std::time::Instant::now())?;
    Ok(Some(format!(
        "merge: {} runs in {} cells from {} shard folders; wrote {}\n",
        s.runs,
        s.cells,
        dirs.len(),
        out.display()
    )))
}

/// `rollrisk kernels`.
fn kernels(
    KernelsArgs {
        ship,
        out,
        speed_kn,
    }: KernelsArgs,
) -> Outcome {
    if !(speed_kn.is_finite() && (0.0..=40.0).contains(&speed_kn)) {
        return Err(usage(format!(
            "--speed-kn = {speed_kn}: must be in [0, 40] knots"
        )));
    }
    let started = std::time::Instant::now();
    let (_, h) = kernels::compute(&ship, rollrisk::units::knots_to_m_s(speed_kn))?;
    kernels::write_outputs(&ship, &h, &out)?;
    Ok(Some(format!(
        "kernels: {} frequencies, {} kernel samples of {:.3} s ({:.0} s memory) in {:.2} s; wrote {}\n",
        h.data.radiation.omega_rad_s.len(),
        h.kernels.samples,
        h.kernels.dt_s,
        h.kernels.memory_s(),
        started.elapsed().as_secs_f64(),
        out.display()
    )))
}

/// `rollrisk hydrostatics`.
fn hydrostatics(
    HydrostaticsArgs {
        ship,
        json,
        draught_m,
        trim_m,
    }: HydrostaticsArgs,
) -> Outcome {
    let (report_, warnings) =
        hydrostatics::hydrostatics_report(&ship, draught_m.map(|d| (d, trim_m.unwrap_or(0.0))))?;
    for w in &warnings {
        eprintln!("rollrisk: {w}");
    }
    if json {
        let text = serde_json::to_string_pretty(&report_)
            .map_err(|e| CommandError::Runtime(e.to_string()))?;
        return Ok(Some(text + "\n"));
    }
    let mut text = report_.to_table();
    if draught_m.is_none()
        && let Some(damping) = hydrostatics::roll_damping_report(&ship)?
    {
        text += &damping.to_table();
    }
    Ok(Some(text))
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            let code = if e.use_stderr() {
                Exit::Config
            } else {
                Exit::Success
            };
            let _ = e.print();
            return ExitCode::from(code as u8);
        }
    };
    let outcome = match cli.command {
        Command::Simulate(args) => simulate(args),
        Command::Run(args) => run_study(args),
        Command::Merge(args) => merge_shards(args),
        Command::Kernels(args) => kernels(args),
        Command::Hydrostatics(args) => hydrostatics(args),
    };
    let code = match outcome {
        Ok(Some(text)) => print_out(&text),
        Ok(None) => Exit::Success,
        Err(Failed::Command(e)) => report(&e),
        Err(Failed::Said(code)) => code,
    };
    ExitCode::from(code as u8)
}
