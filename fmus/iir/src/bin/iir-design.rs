//! Prints a Chebyshev type II low-pass design as JSON, for comparison with
//! scipy (tests/python/test_reference_estimator.py):
//!
//! `iir-design ORDER ATTENUATION_DB EDGE_HZ FS [F1 F2 ...]` prints
//! `{"sos": [[b0, b1, b2, a0, a1, a2], ...], "response": [[f, re, im], ...],
//! "group_delay": [[f, samples], ...]}` with the response and group delay at
//! the frequencies given (Hz).

use armc_iir::{SosCascade, cheby2_lowpass};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if let Err(e) = run(&args) {
        eprintln!("iir-design: {e}");
        std::process::exit(2);
    }
}

fn run(args: &[String]) -> Result<(), String> {
    if args.len() < 4 {
        return Err("usage: iir-design ORDER ATTENUATION_DB EDGE_HZ FS [F ...]".into());
    }
    let num = |i: usize| -> Result<f64, String> {
        args[i]
            .parse::<f64>()
            .map_err(|e| format!("argument {} ({:?}): {e}", i + 1, args[i]))
    };
    let order = args[0]
        .parse::<usize>()
        .map_err(|e| format!("order {:?}: {e}", args[0]))?;
    let (rs, edge, fs) = (num(1)?, num(2)?, num(3)?);
    let sos = cheby2_lowpass(order, rs, edge, fs)?;
    let f = SosCascade::new(&sos);
    let freqs: Vec<f64> = (4..args.len()).map(num).collect::<Result<_, _>>()?;
    let out = serde_json::json!({
        "sos": sos.iter().map(|s| s.row().to_vec()).collect::<Vec<_>>(),
        "response": freqs.iter().map(|&fr| { let h = f.response(fr, fs); vec![fr, h.re, h.im] }).collect::<Vec<_>>(),
        "group_delay": freqs.iter().map(|&fr| vec![fr, f.group_delay(fr, fs)]).collect::<Vec<_>>(),
    });
    println!("{out}");
    Ok(())
}
