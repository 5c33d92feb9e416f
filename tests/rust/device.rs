//! The default loop against `phantom-device` (issue 38, item 3):
//! systems/armc_loop_device.ssd is systems/armc_loop.ssd with the
//! PhantomPlant FMU replaced by a device component, and the loop run against
//! PhantomPlant's model behind the armc device protocol gives the FMU loop's
//! results bit for bit (the same model code through the layer's safe core,
//! the same inputs as f64 bits).

use std::path::{Path, PathBuf};

use armc_master::{RunOptions, load, run};
use armc_tests::workspace_root;
use phantom_device::{ModelDevice, Setup};
use phantom_plant::fmu::PhantomPlant;

/// systems/armc_loop.ssd with PhantomPlant replaced by the device at
/// udp://127.0.0.1:47000 (phantom-device's default port).
fn device_system(base: &str) -> String {
    let a = base
        .find("      <ssd:Component name=\"plant\"")
        .expect("the plant component");
    let b = a + base[a..].find("</ssd:Component>").expect("its end") + "</ssd:Component>".len();
    let plant = base[a..b]
        .replace(
            "type=\"application/x-fmu-sharedlibrary\" source=\"../dist/fmus/PhantomPlant.fmu\"",
            "type=\"application/x-armc-device\" source=\"udp://127.0.0.1:47000\"",
        )
        .replace(
            "        </ssd:Connectors>\n      </ssd:Component>",
            "        </ssd:Connectors>\n        <ssd:Annotations>\n          <ssc:Annotation \
             type=\"org.armc-fmi\"><armc:Device timeout=\"0.1\" onTimeout=\"stop\"/></ssc:Annotation>\n        \
             </ssd:Annotations>\n      </ssd:Component>",
        );
    let text = format!("{}{plant}{}", &base[..a], &base[b..]);
    text.replacen(
        "  name=\"armc_loop\" version=\"1.0\"\n  description=\"",
        "  xmlns:armc=\"https://armc-fmi.invalid/ssp\"\n  name=\"armc_loop_device\" version=\"1.0\"\n  \
         description=\"systems/armc_loop.ssd with PhantomPlant as a device: phantom-device \
         (PhantomPlant's model behind the armc device protocol, udp://127.0.0.1:47000) in place of \
         the FMU. ",
        1,
    )
}

#[test]
fn the_device_system_is_the_default_loop_with_the_plant_a_device() {
    let root = workspace_root();
    let base = std::fs::read_to_string(root.join("systems/armc_loop.ssd")).unwrap();
    let path = root.join("systems/armc_loop_device.ssd");
    let want = device_system(&base);
    if std::env::var_os("ARMC_WRITE_SYSTEMS").is_some() {
        std::fs::write(&path, &want).unwrap();
    }
    let have = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        have == want,
        "{} is not systems/armc_loop.ssd with the plant a device: regenerate it with \
         ARMC_WRITE_SYSTEMS=1 cargo test -p armc-tests --test device",
        path.display()
    );
}

fn out_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("armc-device-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

/// The columns of results.csv by name, as text (the shortest text that
/// reads back as the same f64: equal text is equal bits).
fn columns(dir: &Path) -> Vec<(String, Vec<String>)> {
    let text = std::fs::read_to_string(dir.join("results.csv")).unwrap();
    let mut lines = text.lines();
    let header: Vec<String> = lines
        .next()
        .unwrap()
        .split(',')
        .map(str::to_owned)
        .collect();
    let mut cols: Vec<(String, Vec<String>)> =
        header.into_iter().map(|h| (h, Vec::new())).collect();
    for l in lines {
        for (c, x) in cols.iter_mut().zip(l.split(',')) {
            c.1.push(x.to_owned());
        }
    }
    cols
}

#[test]
fn the_loop_against_phantom_device_gives_the_fmu_loops_bits() {
    let root = workspace_root();
    assert!(
        root.join("dist/fmus/PhantomPlant.fmu").is_file(),
        "dist/fmus is empty: run build-scripts/build-fmus first"
    );
    let setup = Setup {
        parameters: Vec::new(),
        inputs: ["torque1", "torque2", "torque3"].map(String::from).to_vec(),
        outputs: ["position1", "position2", "position3"]
            .map(String::from)
            .to_vec(),
    };
    // The instance is the thread's own (the layer's logger is not Send).
    let (tx, rx) = std::sync::mpsc::channel();
    let server = std::thread::spawn(move || {
        let mut device = ModelDevice::<PhantomPlant>::bind("127.0.0.1:0", &setup)?;
        tx.send(device.local_addr()?.to_string()).unwrap();
        device.serve(Some(1))
    });
    let address = rx.recv().unwrap();

    let stop = 2.0;
    let fmu_out = out_dir("fmu");
    let mut o = RunOptions::new(&fmu_out);
    o.stop_time = Some(stop);
    let outcome = run(&load(&root.join("systems/armc_loop.ssd")).unwrap(), &o);
    assert!(outcome.error.is_none(), "{:?}", outcome.error);

    let dev_out = out_dir("device");
    let mut spec = load(&root.join("systems/armc_loop_device.ssd")).unwrap();
    spec.set_device_address("plant", &address).unwrap();
    let mut o = RunOptions::new(&dev_out);
    o.stop_time = Some(stop);
    let outcome = run(&spec, &o);
    assert!(outcome.error.is_none(), "{:?}", outcome.error);
    server.join().unwrap().unwrap();

    // The device reports its exchanges: one request a step and the run's
    // start, every one answered in time.
    let report = outcome
        .summary
        .components
        .iter()
        .find(|c| c.name == "plant");
    let report = report
        .and_then(|c| c.device.clone())
        .expect("a device report");
    let steps = (stop / 0.0005f64).round() as u64;
    assert_eq!((report.requests, report.replies), (steps + 1, steps + 1));
    assert_eq!(
        report.timeouts + report.late + report.lost + report.foreign,
        0
    );

    let fmu = columns(&fmu_out);
    let dev = columns(&dev_out);
    let mut compared = 0;
    for (name, values) in &dev {
        let Some((_, theirs)) = fmu.iter().find(|(n, _)| n == name) else {
            continue;
        };
        assert!(
            values == theirs,
            "{name} differs between the FMU and the device loop"
        );
        compared += 1;
    }
    // Every column of the device loop is one of the FMU loop's (the device
    // has only its six connectors): time, the heart, the estimate, the
    // torques, the positions.
    assert_eq!(
        compared,
        dev.len(),
        "{:?}",
        dev.iter().map(|c| &c.0).collect::<Vec<_>>()
    );
    for must in ["plant.position1", "plant.position3", "ctrl.torque1"] {
        assert!(dev.iter().any(|(n, _)| n == must), "{must} recorded");
    }
}
