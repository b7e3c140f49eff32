//! Frequency response of the linear model (to be built: issue 3).
