//! Real-time scheduling for control loops, as ros2_control's controller_manager does it: the
//! loop's thread asks for SCHED_FIFO at a priority; where the process may not (no CAP_SYS_NICE,
//! no `rtprio` in limits.conf) it says so and runs on as before.

/// Puts the calling thread under SCHED_FIFO at `priority` (1-99); 0 leaves it as it is.
/// Threads it spawns afterwards inherit the policy, so call it after the DDS threads are up.
pub fn set_thread_fifo(priority: i32) -> Result<(), String> {
    if priority == 0 {
        return Ok(());
    }
    if !(1..=99).contains(&priority) {
        return Err(format!("priority must be in 1..=99, got {priority}"));
    }
    #[cfg(target_os = "linux")]
    {
        let param = libc::sched_param {
            sched_priority: priority,
        };
        // SAFETY: plain syscall on the calling thread with a valid parameter struct.
        let rc =
            unsafe { libc::pthread_setschedparam(libc::pthread_self(), libc::SCHED_FIFO, &param) };
        if rc != 0 {
            return Err(format!(
                "SCHED_FIFO priority {priority} refused ({}); grant it with `ulimit -r` / \
                 limits.conf `rtprio`, or set thread_priority 0",
                std::io::Error::from_raw_os_error(rc)
            ));
        }
        Ok(())
    }
    #[cfg(not(target_os = "linux"))]
    Err("SCHED_FIFO is only set on Linux".into())
}

/// The calling thread's scheduling policy and priority.
#[cfg(target_os = "linux")]
pub fn thread_policy() -> (i32, i32) {
    let mut policy = 0;
    let mut param = libc::sched_param { sched_priority: 0 };
    // SAFETY: reads the calling thread's own parameters into valid locals.
    unsafe { libc::pthread_getschedparam(libc::pthread_self(), &mut policy, &mut param) };
    (policy, param.sched_priority)
}

#[cfg(all(test, target_os = "linux"))]
mod tests {
    use super::*;

    #[test]
    fn zero_keeps_normal_scheduling_and_bad_priorities_are_refused() {
        std::thread::spawn(|| {
            let before = thread_policy();
            assert_eq!(set_thread_fifo(0), Ok(()));
            assert_eq!(thread_policy(), before);
            assert!(set_thread_fifo(100).unwrap_err().contains("1..=99"));
            assert!(set_thread_fifo(-1).is_err());
            // Granted or refused with a reason, depending on the machine's limits.
            match set_thread_fifo(10) {
                Ok(()) => assert_eq!(thread_policy(), (libc::SCHED_FIFO, 10)),
                Err(e) => assert!(e.contains("refused"), "{e}"),
            }
        })
        .join()
        .unwrap();
    }
}
