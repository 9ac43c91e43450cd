//! twinloop-policy
