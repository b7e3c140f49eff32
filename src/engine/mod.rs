//! The half car in Rapier (to be built: issue 4).
