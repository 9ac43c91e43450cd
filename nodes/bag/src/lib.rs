//! twinloop-bag
