//! twinloop-fusion
