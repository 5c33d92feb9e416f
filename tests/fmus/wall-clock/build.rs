//! Generates the Rust model description from the FMU's XML.
fn main() {
    armc_fmi2_xml::build_script("../../modeldescriptions/WallClock.xml");
}
