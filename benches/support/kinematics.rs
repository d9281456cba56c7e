//! Helpers shared by `benches/kinematics.rs` and `examples/ik_stats.rs`, so that both measure the
//! same way on the same kind of poses.

use rand::Rng;
use rand_pcg::Pcg64Mcg;
use rapidvc::kinematics::Pose;
use rapidvc::robot::RobotModel;

/// CPU time of this thread in ns, so a loaded machine does not inflate the figures.
// Reading the thread CPU clock needs the libc call; it only writes the timespec we pass.
#[allow(unsafe_code)]
pub fn cpu_ns() -> u64 {
    let mut ts = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: `ts` is a valid, writable timespec and CLOCK_THREAD_CPUTIME_ID exists on Linux.
    let rc = unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut ts) };
    if rc != 0 {
        return 0;
    }
    ts.tv_sec as u64 * 1_000_000_000 + ts.tv_nsec as u64
}

/// Random joint values within the limits (continuous joints folded into ±7 rad).
pub fn random_q(model: &RobotModel, rng: &mut Pcg64Mcg) -> Vec<f64> {
    model
        .axes
        .iter()
        .map(|a| rng.random_range(a.min.max(-7.0)..=a.max.min(7.0)))
        .collect()
}

/// The same pose as a `k` isometry.
pub fn to_k(p: &Pose) -> k::Isometry3<f64> {
    let t = p.translation;
    let q = p.rotation.quaternion();
    k::Isometry3::from_parts(
        k::Translation3::new(t.x, t.y, t.z),
        k::UnitQuaternion::from_quaternion(k::nalgebra::Quaternion::new(q.w, q.i, q.j, q.k)),
    )
}
