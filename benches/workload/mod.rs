//! What the two criterion benchmarks share: the cases ([`cases`]) and the run settings.

pub mod cases;
pub use cases::*;

/// Short runs, so that the whole matrix takes a minute or two per benchmark file.
pub fn criterion() -> criterion::Criterion {
    criterion::Criterion::default()
        .warm_up_time(std::time::Duration::from_millis(500))
        .measurement_time(std::time::Duration::from_secs(2))
        .sample_size(30)
}
