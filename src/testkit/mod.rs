//! Test doodles and test characters drawn like a hand, each with its truth.
