//! The hot paths do not touch the heap: a counting global allocator proves it for forward
//! kinematics, Jacobians, `J q̇`, `Jᵀ W`, `|V|²_M` and `J#` (fast path and rank-deficient path).

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

use kinestat::catalogue;
use kinestat::catalogue::{Panda, Puma560, Ur5};
use kinestat::dimension::{Mass, MomentOfInertia};
use kinestat::robot::Base;
use kinestat::robot::{JointPositions, JointRates, Joints};
use kinestat::screw::{Twist, TwistShape, Wrench};
use kinestat::Metric;

struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

thread_local! {
    /// This thread's allocations: the tests run on threads of their own, side by side.
    static HERE: core::cell::Cell<usize> = const { core::cell::Cell::new(0) };
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        HERE.with(|n| n.set(n.get() + 1));
        // SAFETY: forwarded unchanged to the system allocator.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: forwarded unchanged to the system allocator.
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// The number of allocations `f` makes (on this thread).
fn allocations<T>(f: impl FnOnce() -> T) -> usize {
    let before = HERE.with(|n| n.get());
    let out = f();
    let after = HERE.with(|n| n.get());
    std::hint::black_box(out);
    assert!(ALLOCATIONS.load(Ordering::SeqCst) >= after - before);
    after - before
}

#[test]
fn hot_paths_do_not_allocate() {
    // Everything set up first (building chains and metrics may allocate nothing either, but
    // it is not the hot path).
    let puma = catalogue::puma560();
    let ur5 = catalogue::ur5();
    let panda = catalogue::panda();
    let q6 = JointPositions::<Puma560>::from_si_array([0.3, -0.7, 0.5, -1.9, 0.4, 1.6]);
    let q6u = JointPositions::<Ur5>::from_si_array([0.3, -0.7, 0.5, -1.9, 0.4, 1.6]);
    let q7 = JointPositions::<Panda>::from_si_array([0.3, -0.7, 0.5, -1.9, 0.4, 1.6, -0.8]);
    let mv =
        Metric::<Mass, TwistShape<Base<Panda>>>::from_diagonal_si([2.0, 2.0, 2.0, 0.1, 0.1, 0.1])
            .unwrap();
    let mq6 = Metric::<MomentOfInertia, Joints<Puma560>>::from_diagonal_si([1.0; 6]).unwrap();
    let mq7 = Metric::<MomentOfInertia, Joints<Panda>>::from_diagonal_si([1.0; 7]).unwrap();
    let v = Twist::<Base<Panda>>::from_si_array([0.1, 0.2, -0.1, 0.3, 0.0, 0.2]);
    let w = Wrench::<Base<Panda>>::from_si_array([1.0, 0.0, 2.0, 0.1, 0.2, 0.0]);
    let rates = JointRates::<Panda>::from_si_array([0.1; 7]);

    assert_eq!(allocations(|| puma.forward_kinematics(&q6)), 0);
    assert_eq!(allocations(|| ur5.forward_kinematics_matrix(&q6u)), 0);
    assert_eq!(allocations(|| panda.forward_kinematics(&q7)), 0);
    assert_eq!(allocations(|| puma.jacobian::<0>(&q6)), 0);
    assert_eq!(allocations(|| ur5.jacobian::<6>(&q6u)), 0);
    assert_eq!(allocations(|| panda.jacobian::<0>(&q7)), 0);
    assert_eq!(allocations(|| panda.jacobian::<4>(&q7)), 0);
    let j7 = panda.jacobian::<0>(&q7).unwrap();
    assert_eq!(allocations(|| j7 * rates), 0);
    assert_eq!(allocations(|| j7.transpose() * w), 0);
    assert_eq!(allocations(|| mv.norm_squared(&v)), 0);
    assert_eq!(
        allocations(|| j7.weighted_inverse(&mv, &mq7).map(|x| x * v)),
        0
    );
    assert_eq!(allocations(|| j7.weighted_right_inverse(&mq7)), 0);
    assert_eq!(allocations(|| j7.kinestatic_filters(&mv, &mq7)), 0);
    // Rank-deficient: the PUMA at its wrist singularity takes the Jacobi-SVD path.
    let singular = JointPositions::<Puma560>::from_si_array([0.3, -0.6, 0.4, 0.8, 0.0, -0.2]);
    let j6 = puma.jacobian::<0>(&singular).unwrap();
    let mv6 =
        Metric::<Mass, TwistShape<Base<Puma560>>>::from_diagonal_si([2.0, 2.0, 2.0, 0.1, 0.1, 0.1])
            .unwrap();
    assert_eq!(allocations(|| j6.weighted_inverse(&mv6, &mq6)), 0);
}

#[test]
fn dynamics_do_not_allocate() {
    use kinestat::dynamics::{Dynamics, Gravity, LinkWrenches};
    use kinestat::robot::{JointAccelerations, JointForces};
    let puma = Dynamics::new(
        catalogue::puma560(),
        &catalogue::puma560_bodies(),
        Gravity::standard(),
    )
    .unwrap();
    let ur5 = Dynamics::new(
        catalogue::ur5(),
        &catalogue::ur5_bodies(),
        Gravity::standard(),
    )
    .unwrap();
    let panda = Dynamics::new(
        catalogue::panda(),
        &catalogue::panda_bodies(),
        Gravity::standard(),
    )
    .unwrap();
    let q6 = JointPositions::<Puma560>::from_si_array([0.3, -0.7, 0.5, -1.9, 0.4, 1.6]);
    let v6 = JointRates::<Puma560>::from_si_array([0.1, 0.2, -0.3, 0.4, 0.5, -0.6]);
    let a6 = JointAccelerations::<Puma560>::from_si_array([1.0; 6]);
    let q6u = JointPositions::<Ur5>::from_si_array([0.3, -0.7, 0.5, -1.9, 0.4, 1.6]);
    let v6u = JointRates::<Ur5>::from_si_array([0.1, 0.2, -0.3, 0.4, 0.5, -0.6]);
    let t6u = JointForces::<Ur5>::from_si_array([1.0; 6]);
    let q7 = JointPositions::<Panda>::from_si_array([0.3, -0.7, 0.5, -1.9, 0.4, 1.6, -0.8]);
    let v7 = JointRates::<Panda>::from_si_array([0.1; 7]);
    let a7 = JointAccelerations::<Panda>::from_si_array([0.5; 7]);
    let t7 = JointForces::<Panda>::from_si_array([2.0; 7]);
    let external: LinkWrenches<Panda> =
        [Wrench::<Base<Panda>>::from_si_array([0.0, 0.0, -5.0, 0.0, 0.0, 0.0]); 7];
    let j7 = panda.kinematics().jacobian_tool(&q7).unwrap();
    assert_eq!(allocations(|| puma.inverse_dynamics(&q6, &v6, &a6)), 0);
    assert_eq!(allocations(|| ur5.forward_dynamics(&q6u, &v6u, &t6u)), 0);
    assert_eq!(allocations(|| panda.inverse_dynamics(&q7, &v7, &a7)), 0);
    assert_eq!(
        allocations(|| panda.inverse_dynamics_with(&q7, &v7, &a7, &external)),
        0
    );
    assert_eq!(allocations(|| panda.forward_dynamics(&q7, &v7, &t7)), 0);
    assert_eq!(allocations(|| panda.gravity_forces(&q7)), 0);
    assert_eq!(allocations(|| panda.bias_forces(&q7, &v7)), 0);
    assert_eq!(allocations(|| panda.joint_inertia(&q7)), 0);
    assert_eq!(allocations(|| panda.joint_inertia_matrix(&q7)), 0);
    assert_eq!(allocations(|| panda.task_inertia(&q7, &j7)), 0);
    assert_eq!(allocations(|| panda.kinetic_energy(&q7, &v7)), 0);
}
