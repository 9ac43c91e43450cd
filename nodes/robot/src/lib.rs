//! twinloop-robot
