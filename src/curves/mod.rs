//! Keyframes, interpolation, rotations and timing curves: the layer beneath
//! every stage (see `lesson-animation-curves.txt`).
