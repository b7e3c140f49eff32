//! Shared test fixtures.

/// Scene text for the paper's car (Table 1, ζ = 0.4 on both axles) named `$name`, followed by
/// `$rest` (the `[run]` table, obstacles, `[engine]`). A `const`-friendly macro: `concat!`
/// of literals.
#[macro_export]
macro_rules! paper_car {
    ($name:literal, $rest:literal) => {
        concat!(
            "\nname = \"",
            $name,
            "\"\n",
            "[vehicle]\nmass_kg = 103.5\npitch_inertia_kg_m2 = 64.35\n",
            "[vehicle.front]\ncg_distance_m = 0.708\nstiffness_n_per_m = 9859.46\ndamping_ratio = 0.4\n",
            "[vehicle.rear]\ncg_distance_m = 0.630\nstiffness_n_per_m = 18402.70\ndamping_ratio = 0.4\n",
            $rest
        )
    };
}
