//! twinloop-twin
