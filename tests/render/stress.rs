//! The numerical stress suite must be all zeros (see `raytree stress` for the table).

#[test]
fn the_stress_table_is_all_zeros() {
    let rows = raytree::stress::run_all(1_000_000);
    let table = raytree::stress::table(&rows);
    println!("{table}");
    assert!(
        rows.iter().all(|r| r.rays > 0),
        "every case cast rays:\n{table}"
    );
    assert!(rows.iter().all(|r| r.failures() == 0), "\n{table}");
}
