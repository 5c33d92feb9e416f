//! `armc`: run, sweep, inspect and plot co-simulations of FMI 2.0 CS FMUs.

use std::path::PathBuf;
use std::process::ExitCode;

use armc_master::plan::Mode;
use armc_master::simulation::{Assignment, RunOptions};
use armc_master::sweep::{self, Axis};
use armc_master::{MasterError, info, plot, ssp};
use clap::{Args, CommandFactory, Parser, Subcommand, ValueEnum};

#[derive(Parser)]
#[command(
    name = "armc",
    version = armc_master::build_info::LONG_VERSION,
    about = "Co-simulation master for FMI 2.0 Co-Simulation FMUs: SSP 1.0 systems or a bare FMU"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Clone, Copy, ValueEnum)]
enum ModeArg {
    GaussSeidel,
    Jacobi,
}

#[derive(Args)]
struct Common {
    /// The system: an .ssp archive, an .ssd file, a directory with
    /// SystemStructure.ssd, or a bare .fmu (its variables named without a
    /// component in --set, --input and --record)
    system: PathBuf,
    /// Start time (s); default: the system's DefaultExperiment
    #[arg(long)]
    start_time: Option<f64>,
    /// Stop time (s); default: the system's DefaultExperiment
    #[arg(long)]
    stop_time: Option<f64>,
    /// Start, stop, step and relative tolerance from an FMI Cross-Check
    /// `_ref.opt` file (StartTime, StopTime, StepSize, RelTol); --start-time,
    /// --stop-time and --step override it
    #[arg(long, value_name = "REF_OPT")]
    options: Option<PathBuf>,
    /// Base communication step (s); default: the system's annotation
    #[arg(long)]
    step: Option<f64>,
    /// Drive an input from a file: `component.variable=PATH[#COLUMN|#CHANNEL][,hold|,linear]`;
    /// a CSV file alone (PATH.csv) drives every input its columns name
    /// (component.variable, or the variable of a bare FMU), linearly
    #[arg(long = "input", value_name = "C.V=FILE")]
    inputs: Vec<String>,
    /// Record only these outputs (component.variable); default: every output
    #[arg(long = "record", value_name = "C.V")]
    record: Vec<String>,
    /// Record every this many seconds (a multiple of the step)
    #[arg(long)]
    output_interval: Option<f64>,
    /// The results file: results.csv or results.parquet (one float64 column
    /// per signal)
    #[arg(long, value_enum, default_value = "csv")]
    format: armc_master::results::Format,
    /// Coupling scheme
    #[arg(long, value_enum, default_value = "gauss-seidel")]
    mode: ModeArg,
    /// Stop the run when one FMI call lasts longer than this many seconds (a
    /// hung FMU); the results up to the last finished step are kept
    #[arg(long, value_name = "SECONDS")]
    call_time_limit: Option<f64>,
}

#[derive(Subcommand)]
enum Command {
    /// Print the command-line reference as Markdown (the guide's cli.md)
    #[command(hide = true)]
    CliReference,
    /// Run a system; writes DIR/results.csv (or .parquet) and DIR/summary.json
    Run {
        #[command(flatten)]
        common: Common,
        /// Set a parameter or start value: component.variable=value
        #[arg(long = "set", value_name = "C.V=VALUE")]
        sets: Vec<String>,
        /// Output directory
        #[arg(long, default_value = "out")]
        out: PathBuf,
        /// Time each component's FMI calls against the master's own time
        #[arg(long)]
        profile: bool,
        /// Pace the run to the wall clock: communication point n is due at
        /// start + n·step/FACTOR on the monotonic clock (FACTOR 1, real time,
        /// if not given); summary.json reports the steps' lateness
        /// (percentiles, misses) and DIR/lateness.csv holds each one's
        #[arg(long, value_name = "FACTOR", num_args = 0..=1, default_missing_value = "1")]
        real_time: Option<f64>,
        /// With --real-time, what a step that finishes after the next point
        /// was due does: continue (catch up), skip (drop the deadlines
        /// passed) or stop (the run, keeping its results)
        #[arg(long, default_value = "continue", value_parser = ["continue", "skip", "stop"])]
        overrun: String,
        /// Point a device component at another address than its source's:
        /// component=host:port (repeatable)
        #[arg(long = "device", value_name = "C=HOST:PORT")]
        devices: Vec<String>,
        /// Host each FMU instance in a child process: an FMU that crashes,
        /// aborts, exits or hangs (past --call-time-limit) is reported with
        /// the component, the call and the time, and the results are kept
        #[arg(long)]
        isolate: bool,
    },
    /// Serve one FMU instance over stdin and stdout (the child of `run
    /// --isolate`)
    #[command(hide = true)]
    HostFmu {
        /// The .fmu file
        fmu: PathBuf,
        /// The instance name
        instance: String,
    },
    /// Run the Cartesian grid of the --set lists in parallel; writes DIR/sweep.csv
    Sweep {
        #[command(flatten)]
        common: Common,
        /// A swept variable: component.variable=v1,v2,...
        #[arg(long = "set", value_name = "C.V=V1,V2,...", required = true)]
        sets: Vec<String>,
        /// Parallel workers
        #[arg(long, default_value_t = 1)]
        jobs: usize,
        /// Output directory
        #[arg(long, default_value = "out/sweep")]
        out: PathBuf,
    },
    /// Pack a system and every file it references into one .ssp archive
    Pack {
        /// The system: an .ssd file or a directory with SystemStructure.ssd
        system: PathBuf,
        /// The archive to write
        #[arg(long)]
        out: PathBuf,
    },
    /// Import an FMI Cross-Check tree (fmus/2.0/cs/linux64/TOOL/VERSION/MODEL/)
    /// as an importing tool: run each model with its _in.csv and _ref.opt,
    /// compare with _ref.csv by the cross-check's tube rule, write the
    /// results tree and summary.md
    CrossCheck {
        /// The tree (holding fmus/, or fmus/ itself)
        dir: PathBuf,
        /// Where the results tree and summary.md go
        #[arg(long, default_value = "out/cross-check")]
        out: PathBuf,
    },
    /// Print a summary of an FMU's model description
    Info {
        /// The .fmu file
        fmu: PathBuf,
    },
    /// Plot columns of a results.csv or results.parquet over time
    Plot {
        /// The results.csv or results.parquet
        results: PathBuf,
        /// Columns to plot (comma-separated or repeated)
        #[arg(long, value_delimiter = ',', required = true)]
        vars: Vec<String>,
        /// Output file, .png or .svg; the figure's texts are written beside it
        /// as .json
        #[arg(long)]
        out: PathBuf,
        /// The column on the x axis
        #[arg(long, default_value = "time")]
        x: String,
        /// The title (default: the columns against the x column)
        #[arg(long)]
        title: Option<String>,
        /// The x axis label, with its unit (default: "time (s)", or the x column)
        #[arg(long)]
        x_label: Option<String>,
        /// The y axis label, with its unit (default: the columns' names)
        #[arg(long)]
        y_label: Option<String>,
        /// The caption below the chart (default: the results file)
        #[arg(long)]
        caption: Option<String>,
        /// Draw the histogram of the one column --vars names (50 bins from 0
        /// to its largest value; a .png), e.g. a paced run's lateness.csv
        #[arg(long)]
        histogram: bool,
    },
}

/// For a bare FMU, `var=…` names the one component's variable: `Model.var=…`.
fn qualify(system: &ssp::SystemSpec, names: &[String]) -> Vec<String> {
    match system.components.as_slice() {
        [only] if system.path.extension().is_some_and(|e| e == "fmu") => names
            .iter()
            .map(|n| {
                if n.starts_with(&format!("{}.", only.name)) {
                    n.clone()
                } else {
                    format!("{}.{n}", only.name)
                }
            })
            .collect(),
        _ => names.to_vec(),
    }
}

/// The `--input`s as `C.V=FILE#COLUMN,…`: a CSV file given alone stands
/// for one per column (the FMI Cross-Check's `_in.csv`).
fn expand_inputs(inputs: &[String]) -> Result<Vec<String>, MasterError> {
    let mut out = Vec::new();
    for i in inputs {
        if i.contains('=') {
            out.push(i.clone());
            continue;
        }
        let path = std::path::Path::new(i);
        for column in armc_master::file_inputs::csv_columns(path)? {
            out.push(format!("{column}={i}#{column},linear"));
        }
    }
    Ok(out)
}

fn options(c: &Common, system: &ssp::SystemSpec, out: PathBuf) -> Result<RunOptions, MasterError> {
    let mut o = RunOptions::new(out);
    if let Some(f) = &c.options {
        armc_master::cross_check::read_ref_opt(f)?.apply(&mut o);
    }
    o.start_time = c.start_time.or(o.start_time);
    o.stop_time = c.stop_time.or(o.stop_time);
    o.step = c.step.or(o.step);
    o.inputs = qualify(system, &expand_inputs(&c.inputs)?)
        .iter()
        .map(|s| Assignment::parse(s))
        .collect::<Result<_, _>>()?;
    o.record = (!c.record.is_empty()).then(|| qualify(system, &c.record));
    o.output_interval = c.output_interval;
    o.format = c.format;
    o.mode = match c.mode {
        ModeArg::GaussSeidel => Mode::GaussSeidel,
        ModeArg::Jacobi => Mode::Jacobi,
    };
    o.progress = true;
    o.call_time_limit = c
        .call_time_limit
        .map(|s| {
            std::time::Duration::try_from_secs_f64(s)
                .ok()
                .filter(|d| !d.is_zero())
                .ok_or_else(|| {
                    MasterError::system(format!(
                        "--call-time-limit {s}: not a positive number of seconds"
                    ))
                })
        })
        .transpose()?;
    Ok(o)
}

fn main_inner(cli: Cli) -> Result<ExitCode, MasterError> {
    match cli.command {
        Command::Run {
            common,
            sets,
            out,
            profile,
            real_time,
            overrun,
            devices,
            isolate,
        } => {
            let mut system = ssp::load(&common.system)?;
            for d in &devices {
                let (name, address) = d.split_once('=').ok_or_else(|| {
                    MasterError::system(format!("--device {d}: expected component=host:port"))
                })?;
                system.set_device_address(name, address)?;
            }
            let mut o = options(&common, &system, out.clone())?;
            o.sets = qualify(&system, &sets)
                .iter()
                .map(|s| Assignment::parse(s))
                .collect::<Result<_, _>>()?;
            o.profile = profile;
            if isolate {
                o.isolate = Some(std::env::current_exe().map_err(|e| {
                    MasterError::system(format!("--isolate: where is this program? {e}"))
                })?);
            }
            o.real_time = real_time
                .map(|factor| {
                    Ok::<_, MasterError>(armc_master::pacing::RealTime {
                        factor,
                        overrun: overrun.parse().map_err(MasterError::system)?,
                    })
                })
                .transpose()?;
            let outcome = armc_master::run(&system, &o);
            let s = &outcome.summary;
            for c in &s.components {
                if let Some(d) = &c.device {
                    println!(
                        "device {} (udp://{}): {} requests, {} replies; {} timeouts ({} held), \
                         {} late, {} lost, {} out of order, {} duplicates, {} foreign; round trip \
                         mean {:.1} µs, max {:.1}",
                        c.name,
                        d.address,
                        d.requests,
                        d.replies,
                        d.timeouts,
                        d.held,
                        d.late,
                        d.lost,
                        d.out_of_order,
                        d.duplicates,
                        d.foreign,
                        d.round_trip_mean_s * 1e6,
                        d.round_trip_max_s * 1e6
                    );
                }
            }
            if let Some(r) = &s.real_time {
                println!(
                    "real time (factor {}, {:.1} µs a step): lateness p50 {:.1} µs, p99 {:.1}, \
                     p99.9 {:.1}, max {:.1}; {} of {} steps missed (longest run {}); memory {}; {}",
                    r.factor,
                    r.period_us,
                    r.lateness_us.p50,
                    r.lateness_us.p99,
                    r.lateness_us.p99_9,
                    r.lateness_us.max,
                    r.misses,
                    r.steps,
                    r.longest_miss_run,
                    if r.memory_locked {
                        "locked".to_string()
                    } else {
                        format!(
                            "not locked ({})",
                            r.memory_lock_error.as_deref().unwrap_or("?")
                        )
                    },
                    r.scheduling
                );
            }
            match outcome.error {
                Some(e) => {
                    eprintln!("armc run: {e}");
                    if std::path::Path::new(&s.results).is_file() {
                        eprintln!(
                            "results up to t = {} s are in {}",
                            s.simulated_time_s + s.start_time,
                            s.results
                        );
                    }
                    Ok(ExitCode::FAILURE)
                }
                None => {
                    println!(
                        "{}: {} steps to t = {} s in {:.3} s (real-time factor {:.1}); {}",
                        s.system,
                        s.steps,
                        s.stop_time,
                        s.wall_time_s,
                        s.real_time_factor,
                        out.display()
                    );
                    Ok(ExitCode::SUCCESS)
                }
            }
        }
        Command::Sweep {
            common,
            sets,
            jobs,
            out,
        } => {
            let system = ssp::load(&common.system)?;
            let o = options(&common, &system, out.clone())?;
            let axes: Vec<Axis> = sets
                .iter()
                .map(|s| Axis::parse(s))
                .collect::<Result<_, _>>()?;
            let n: usize = axes.iter().map(|a| a.values.len()).product();
            let failed = sweep::sweep(&system, &axes, &o, jobs, &out)?;
            println!(
                "{n} points, {failed} failed: {}",
                out.join("sweep.csv").display()
            );
            Ok(if failed == 0 {
                ExitCode::SUCCESS
            } else {
                ExitCode::from(3)
            })
        }
        Command::Pack { system, out } => {
            let packed = armc_master::pack::pack(&system, &out)?;
            for (name, from) in &packed.entries {
                match from {
                    Some(f) => println!("{name} <- {}", f.display()),
                    None => println!("{name}"),
                }
            }
            println!("{}", packed.path.display());
            Ok(ExitCode::SUCCESS)
        }
        Command::CrossCheck { dir, out } => {
            let runs = armc_master::cross_check::run_tree(&dir, &out)?;
            print!("{}", armc_master::cross_check::summary_table(&runs));
            println!("\n{}", out.join("summary.md").display());
            Ok(if runs.iter().all(|r| r.verdict.name() == "passed") {
                ExitCode::SUCCESS
            } else {
                ExitCode::from(3)
            })
        }
        Command::Info { fmu } => {
            print!("{}", info::info(&fmu)?);
            Ok(ExitCode::SUCCESS)
        }
        Command::HostFmu { fmu, instance } => {
            armc_master::isolate::serve(&fmu, &instance).map_err(|e| {
                MasterError::component(&instance, format!("host-fmu {}: {e}", fmu.display()))
            })?;
            Ok(ExitCode::SUCCESS)
        }
        Command::CliReference => {
            print!("{}", armc_master::cli_reference::markdown(&Cli::command()));
            Ok(ExitCode::SUCCESS)
        }
        Command::Plot {
            results,
            vars,
            out,
            x,
            title,
            x_label,
            y_label,
            caption,
            histogram,
        } => {
            if histogram {
                let [var] = vars.as_slice() else {
                    return Err(MasterError::system(
                        "--histogram draws one column: give one in --vars",
                    ));
                };
                if out.extension().is_none_or(|e| e != "png") {
                    return Err(MasterError::system(format!(
                        "--histogram writes a .png, not {}",
                        out.display()
                    )));
                }
                let values = plot::read_named(&results, std::slice::from_ref(var))?.remove(0);
                let fig = plot::Figure {
                    title: title.unwrap_or_else(|| format!("histogram of {var}")),
                    x_label: x_label.unwrap_or_else(|| var.clone()),
                    y_label: y_label.unwrap_or_else(|| "fraction of the samples".into()),
                    legend: Vec::new(),
                    caption: caption.unwrap_or_else(|| format!("from {}", results.display())),
                };
                plot::histogram(&out, &fig, &values, 50).map_err(MasterError::system)?;
                println!("{}", out.display());
                return Ok(ExitCode::SUCCESS);
            }
            let opts = plot::PlotOptions {
                x: Some(x),
                title,
                x_label,
                y_label,
                caption,
            };
            plot::plot_with(&results, &vars, &opts, &out)?;
            println!("{}", out.display());
            Ok(ExitCode::SUCCESS)
        }
    }
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match main_inner(cli) {
        Ok(code) => code,
        Err(e) => {
            eprintln!("armc: {e}");
            ExitCode::FAILURE
        }
    }
}
