//! The worker pool's tasks (issue 20): a chart's rows sent as JSON messages and worked on
//! elsewhere come back equal, bit for bit, to the chart counted on one thread; a message that is
//! not a task gets a typed error back, never a panic.

use crate::common::charts::*;
use shimmy_core::job::{JobError, Task, TaskOutput, reply_of_json, run_json};
use shimmy_core::model::ModelKind;
use shimmy_core::stability::chart::StabilityChart;
use shimmy_core::stability::plane::DimensionalPlane;

/// Every band of `chart` through the JSON round trip of a worker message, put back in.
fn through_messages(mut chart: StabilityChart, rows_per_band: usize) -> StabilityChart {
    let mut bands = Vec::new();
    while let Some(b) = chart.next_band(rows_per_band) {
        bands.push(b);
    }
    // answered out of order, as a pool may
    for band in bands.into_iter().rev() {
        let reply = run_json(&Task::ChartBand(band).to_json());
        match reply_of_json(&reply) {
            Ok(TaskOutput::ChartBand(out)) => chart.put_band(out),
            Err(e) => panic!("a band failed: {e}"),
        }
    }
    assert!(chart.is_complete());
    chart
}

#[test]
fn a_chart_counted_in_bands_through_messages_equals_the_one_thread_chart() {
    // an irregular window (axis values with long decimal expansions) and band sizes that do not
    // divide the rows
    let s = spec(
        ModelKind::String,
        0.013,
        (0.0123, 0.4567),
        (0.0, 5.4321),
        37,
    );
    let single = StabilityChart::new(&s).unwrap().compute_all();
    for rows in [1, 5, 37] {
        let pooled = through_messages(StabilityChart::new(&s).unwrap(), rows);
        assert_eq!(pooled.unstable, single.unstable, "bands of {rows} rows");
    }
    let rig = DimensionalPlane::rig(3.17);
    let chart = || StabilityChart::new_dimensional(rig, (0.05, 4.0), (0.0, 0.3), 23, 19).unwrap();
    let single = chart().compute_all();
    assert_eq!(through_messages(chart(), 4).unstable, single.unstable);
}

#[test]
fn a_message_that_is_not_a_task_gets_a_typed_error() {
    for bad in ["", "{}", "nonsense", "{\"ChartBand\":{\"v_axis\":[1]}}"] {
        match reply_of_json(&run_json(bad)) {
            Err(JobError::BadInput(why)) => assert!(why.starts_with("not a task"), "{why}"),
            other => panic!("{bad:?} gave {other:?}"),
        }
    }
    // a well-formed band of absurd size or with NaN coordinates is refused by its check
    let s = spec(ModelKind::String, 0.02, (0.0, 0.5), (0.0, 6.0), 4);
    let mut c = StabilityChart::new(&s).unwrap();
    let mut band = c.next_band(4).unwrap();
    band.v_axis = vec![0.1; 5000];
    assert!(matches!(
        Task::ChartBand(band.clone()).run(),
        Err(JobError::BadInput(_))
    ));
    band.v_axis = vec![f64::NAN; 4];
    let json = Task::ChartBand(band).to_json();
    assert!(matches!(
        reply_of_json(&run_json(&json)),
        Err(JobError::BadInput(_))
    ));
}
