//! `phantom-device`: PhantomPlant's model behind the armc device protocol on
//! a UDP port, in place of the PhantomPlant FMU
//! (`systems/armc_loop_device.ssd`).

use std::io::Write;

use clap::Parser;
use phantom_device::{ModelDevice, Setup};
use phantom_plant::fmu::PhantomPlant;

/// PhantomPlant's model behind the armc device protocol (one UDP datagram
/// each way per step) on a local port.
#[derive(Parser)]
#[command(name = "phantom-device", version)]
struct Cli {
    /// Where to listen (host:port; port 0 takes a free one, printed at start)
    #[arg(long, default_value = "127.0.0.1:47000")]
    bind: String,
    /// A PhantomPlant parameter for every run (NAME=VALUE; repeatable)
    #[arg(long = "set", value_name = "NAME=VALUE")]
    sets: Vec<String>,
    /// The inputs of a request, in order (the device component's input connectors)
    #[arg(long, value_delimiter = ',', default_value = "torque1,torque2,torque3")]
    inputs: Vec<String>,
    /// The outputs of a reply, in order (its output connectors)
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "position1,position2,position3"
    )]
    outputs: Vec<String>,
    /// Exit after this many runs have ended (default: serve until killed)
    #[arg(long)]
    runs: Option<u64>,
    /// Ask for locked memory and SCHED_FIFO, as `armc run --real-time` does
    /// (where the system refuses, it says so and serves anyway)
    #[arg(long)]
    real_time: bool,
}

fn main() {
    let cli = Cli::parse();
    let parameters = match cli
        .sets
        .iter()
        .map(|s| {
            s.split_once('=')
                .map(|(n, v)| (n.trim().to_owned(), v.to_owned()))
                .ok_or_else(|| format!("--set {s}: expected NAME=VALUE"))
        })
        .collect::<Result<Vec<_>, _>>()
    {
        Ok(p) => p,
        Err(e) => fail(&e),
    };
    let setup = Setup {
        parameters,
        inputs: cli.inputs,
        outputs: cli.outputs,
    };
    let process = cli
        .real_time
        .then(armc_device_protocol::process::ProcessSetup::ask);
    let mut device =
        ModelDevice::<PhantomPlant>::bind(&cli.bind, &setup).unwrap_or_else(|e| fail(&e));
    let at = device.local_addr().unwrap_or_else(|e| fail(&e));
    let process = process.map_or(String::new(), |p| {
        format!(
            "; memory {}; {}",
            p.memory_locked
                .map_or_else(|e| format!("not locked ({e})"), |()| "locked".into()),
            p.scheduling
        )
    });
    println!(
        "phantom-device: PhantomPlant at udp://{at}; inputs {}; outputs {}{process}",
        setup.inputs.join(", "),
        setup.outputs.join(", ")
    );
    let _ = std::io::stdout().flush();
    if let Err(e) = device.serve(cli.runs) {
        fail(&e);
    }
}

fn fail(e: &str) -> ! {
    eprintln!("phantom-device: {e}");
    std::process::exit(1)
}
