//! Kinematics with no knowledge of RAPID: rotations, frames, DH and URDF forward kinematics, inverse kinematics and configuration data (issue 3).
