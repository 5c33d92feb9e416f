//! Driving PhantomPlant through the fmi crate, shared by the integration tests,
//! the state-replay helper and the benchmark.

use armc_fmi2_xml::ModelDescription;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};

use crate::vrs;

/// The communication step used throughout: the default internal step, 0.5 ms.
pub const H: f64 = 0.0005;
/// The outputs, in the order of [`Bits`].
pub const OUTPUTS: [&str; 6] = [
    "position1",
    "position2",
    "position3",
    "velocity1",
    "velocity2",
    "velocity3",
];
/// The inputs.
pub const TORQUES: [&str; 3] = ["torque1", "torque2", "torque3"];

/// One step's outputs as bit patterns, for exact comparison.
pub type Bits = [u64; 6];

/// A torque pattern (N·mm) that excites the three axes differently.
pub fn pattern(seed: f64) -> impl Fn(usize) -> [f64; 3] {
    move |k| {
        let t = k as f64 * H;
        [
            seed * (12.0 * t).sin(),
            0.5 * seed * (25.0 * t).cos(),
            if k % 300 < 150 { seed } else { -seed },
        ]
    }
}

/// Steps k0..k0+n with time t = k·H, returning the outputs after each step.
pub fn advance(
    inst: &mut InstanceCS,
    md: &ModelDescription,
    k0: usize,
    n: usize,
    torque: &impl Fn(usize) -> [f64; 3],
) -> Result<Vec<Bits>, String> {
    let (tv, ov) = (vrs(md, &TORQUES), vrs(md, &OUTPUTS));
    let mut out = Vec::with_capacity(n);
    for k in k0..k0 + n {
        let t = k as f64 * H;
        inst.set_real(&tv, &torque(k))
            .map_err(|e| format!("fmi2SetReal at t = {t}: {e}"))?;
        inst.do_step(t, H, true)
            .map_err(|e| format!("fmi2DoStep at t = {t}: {e}"))?;
        let mut y = [0.0; 6];
        inst.get_real(&ov, &mut y)
            .map_err(|e| format!("fmi2GetReal at t = {}: {e}", t + H))?;
        out.push(y.map(f64::to_bits));
    }
    Ok(out)
}

/// Formats outputs one step per line, as hexadecimal bit patterns.
pub fn to_hex_lines(bits: &[Bits]) -> String {
    bits.iter()
        .map(|b| {
            b.iter()
                .map(|x| format!("{x:016x}"))
                .collect::<Vec<_>>()
                .join(" ")
                + "\n"
        })
        .collect()
}

/// Parses [`to_hex_lines`].
pub fn from_hex_lines(text: &str) -> Result<Vec<Bits>, String> {
    text.lines()
        .map(|l| {
            let v = l
                .split_whitespace()
                .map(|x| u64::from_str_radix(x, 16).map_err(|e| format!("'{x}': {e}")))
                .collect::<Result<Vec<u64>, _>>()?;
            v.try_into()
                .map_err(|v: Vec<u64>| format!("{} values on a line, expected 6", v.len()))
        })
        .collect()
}

/// Setup, Initialization mode with the given initial positions, exit.
pub fn initialise(
    inst: &mut InstanceCS,
    md: &ModelDescription,
    y0: [f64; 3],
) -> Result<(), String> {
    inst.setup_experiment(None, 0.0, None)
        .map_err(|e| format!("fmi2SetupExperiment: {e}"))?;
    Common::enter_initialization_mode(inst)
        .map_err(|e| format!("fmi2EnterInitializationMode: {e}"))?;
    inst.set_real(
        &vrs(
            md,
            &["initialPosition1", "initialPosition2", "initialPosition3"],
        ),
        &y0,
    )
    .map_err(|e| format!("fmi2SetReal: {e}"))?;
    Common::exit_initialization_mode(inst)
        .map_err(|e| format!("fmi2ExitInitializationMode: {e}"))?;
    Ok(())
}
