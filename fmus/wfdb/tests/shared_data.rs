//! The real recordings of ../shared/data (or $ARMC_DATA_DIR). Skipped, with a
//! message, where the data is absent.

use std::path::PathBuf;

use armc_wfdb::{Record, is_beat, read_annotations};

fn data() -> Option<PathBuf> {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..");
    armc_wfdb::test_data(&root, "mitdb-ds1").map(|_| armc_wfdb::data_dir(&root))
}

/// MIT-BIH 119: 650,000 samples per channel at 360 Hz; the header's initial
/// values and checksums are checked while reading; 1,987 beats (the
/// database's directory lists 1,543 N and 444 V for record 119).
#[test]
fn mitdb_119_reads_with_its_checksums() {
    let Some(d) = data() else { return };
    let r = Record::read(&d.join("mitdb-ds1/119.hea")).unwrap();
    assert_eq!((r.len(), r.header.fs), (650_000, 360.0));
    assert_eq!(r.signal("MLII").unwrap(), 0);
    let a = read_annotations(&d.join("mitdb-ds1/119.atr")).unwrap();
    let beats: Vec<_> = a.iter().filter(|x| is_beat(x.symbol())).collect();
    assert_eq!(beats.len(), 1987);
    assert_eq!(beats.iter().filter(|x| x.symbol() == "V").count(), 444);
}

/// The 22 DS1 records hold 51,021 reference beats (issue 5; the usual DS1 count).
#[test]
fn mitdb_ds1_beat_total() {
    let Some(d) = data() else { return };
    let records = [
        101, 106, 108, 109, 112, 114, 115, 116, 118, 119, 122, 124, 201, 203, 205, 207, 208, 209,
        215, 220, 223, 230,
    ];
    let total: usize = records
        .iter()
        .map(|r| {
            read_annotations(&d.join(format!("mitdb-ds1/{r}.atr")))
                .unwrap()
                .iter()
                .filter(|a| is_beat(a.symbol()))
                .count()
        })
        .sum();
    assert_eq!(total, 51_021);
}

/// LUDB record 1: 12 leads, 5,000 samples at 500 Hz, format 16 (checksums
/// checked); on lead ii each P, N, t peak stands inside its ( … ).
#[test]
fn ludb_1_reads_with_its_checksums() {
    let Some(d) = data() else { return };
    let r = Record::read(&d.join("ludb-1-100/1.hea")).unwrap();
    assert_eq!(
        (r.len(), r.header.signals.len(), r.header.fs),
        (5000, 12, 500.0)
    );
    let a = read_annotations(&d.join("ludb-1-100/1.ii")).unwrap();
    let peaks = a
        .iter()
        .filter(|x| matches!(x.symbol(), "p" | "N" | "t"))
        .count();
    assert!(peaks >= 3, "{peaks} peaks");
    for w in a.windows(3) {
        if matches!(w[1].symbol(), "p" | "N" | "t") {
            assert_eq!((w[0].symbol(), w[2].symbol()), ("(", ")"));
        }
    }
}
