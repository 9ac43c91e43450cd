//! How our DDS participant is built, so large messages (camera images, point clouds) flow both
//! ways between twinloop and Fast DDS (rclpy/rclcpp) nodes.
//!
//! Found with `twinloop dds-bench` (tests/interop/large/) against rclpy 9 / Fast DDS 3.2 and
//! RustDDS 0.15.1:
//!
//! * **rclpy -> Rust, reliable, fragmented samples, stall after ~150 samples.** Our reader
//!   advertised a unicast and a multicast (239.255.0.1, user-traffic port) locator, and the
//!   Fast DDS writer sent every DATA_FRAG datagram to both, so each fragment arrived twice.
//!   RustDDS's fragment assembler does not check whether a sequence number was already
//!   delivered: the second copy of a sample's last datagram(s), arriving after the first copy
//!   completed it, opens a fresh assembly buffer that can never complete. One such stale
//!   buffer per sample; they are only reclaimed after 10 s idle, and at more than 128 per
//!   writer a reliable reader evicts the *newest* buffer, which is the sample it is waiting
//!   for. At 30 Hz that cap is reached after ~4.3 s (128 samples plus a few), and from then
//!   on no fragmented sample completes. At 10 Hz only ~100 buffers ever coexist, so it works.
//!   Fix: our participant does not open the user-traffic multicast listener, so it advertises
//!   no user multicast locator and peers send user data to it by unicast only. Discovery
//!   multicast (SPDP, port 7400 + 250 * domain) is untouched, so discovery on a LAN works
//!   as before. See [`UserMulticastGuard`] for how.
//! * **Rust -> rclpy, images lost.** A 900 KB image leaves RustDDS as a burst of UDP datagrams
//!   (~64 KB each on loopback, ~1.4 KB on Ethernet) faster than the rclpy process reads them;
//!   Fast DDS keeps its sockets at the OS default receive buffer (208 KiB on Linux), which
//!   overflows. That is a receiver-side setting: the rclpy side needs the Fast DDS profile in
//!   tests/fastdds_profile.xml (4 MiB socket buffers) and the kernel must allow it
//!   (`net.core.rmem_max`). Our own sockets ask for [`SOCKET_BUFFER_BYTES`].
//! * **Rust -> Rust, 140 MB/s of images (`bag record`) with the OS default socket buffers.**
//!   Linux gives a UDP socket 208 KiB by default (raising it past `net.core.rmem_max` needs
//!   CAP_NET_ADMIN); a set of six camera images is 4.6 MB of back-to-back 64 KB datagrams.
//!   Before the fixes in `nodes/vendor/rustdds/PATCHES.md`, 85 % of the images were lost,
//!   reliable: the burst overflowed the receiver's socket while its event loop was busy, and
//!   the repairs came in bursts too. RustDDS now repairs fragments in runs. A process that may
//!   (CAP_NET_ADMIN) raises its kernel buffers (SO_RCVBUFFORCE); one that may not reads its
//!   sockets on receive threads that queue up to [`FORCED_RECEIVE_BUFFER_BYTES`] for the event
//!   loop, and paces each destination to [`SEND_RATE_LIMIT_BYTES_PER_S`] after a 128 KiB burst.
//!   `TWINLOOP_DDS_OS_SOCKET_BUFFERS=1` leaves the socket buffers at the OS default, as a
//!   process without the capability gets them.

use rustdds::{DomainParticipant, DomainParticipantBuilder};
use std::net::UdpSocket;
use std::time::{Duration, Instant};

/// SO_RCVBUF / SO_SNDBUF asked for on every RustDDS socket: room for several 900 KB images.
/// Linux clamps it to net.core.rmem_max / wmem_max.
pub const SOCKET_BUFFER_BYTES: usize = 8 * 1024 * 1024;

/// The receive threads' queue, and SO_RCVBUFFORCE asked for on the participant's UDP sockets
/// when the process may exceed `net.core.rmem_max`: 32 MiB is about 230 ms of the twin's
/// 140 MB/s camera load, so a receiving process descheduled for that long loses nothing.
/// Memory is only used while datagrams wait.
pub const FORCED_RECEIVE_BUFFER_BYTES: usize = 32 * 1024 * 1024;

/// What participants built after [`set_forced_receive_buffer_bytes`] ask for instead of
/// [`FORCED_RECEIVE_BUFFER_BYTES`] (0: the default).
static FORCED_RECEIVE_BUFFER_OVERRIDE: std::sync::atomic::AtomicUsize =
    std::sync::atomic::AtomicUsize::new(0);

/// Sets the receive queue and SO_RCVBUFFORCE size of participants created from now on, for a process that must
/// ride out long stalls at a high data rate (`bag record` on a loaded machine). The memory is
/// only taken while datagrams wait, but a stalled process can then hold that much per socket.
pub fn set_forced_receive_buffer_bytes(bytes: usize) {
    FORCED_RECEIVE_BUFFER_OVERRIDE.store(bytes, std::sync::atomic::Ordering::Relaxed);
}

fn forced_receive_buffer_bytes() -> usize {
    match FORCED_RECEIVE_BUFFER_OVERRIDE.load(std::sync::atomic::Ordering::Relaxed) {
        0 => FORCED_RECEIVE_BUFFER_BYTES,
        n => n,
    }
}

/// Bytes per second one destination gets from this process after a 128 KiB burst (RustDDS's
/// send pacing), when this process cannot raise its receive buffers (nor, then, can the
/// twinloop peers it sends to): a burst of camera images then no longer overflows a receiver's
/// 208 KiB socket while it waits to be scheduled. The pacing sleeps, which on a host loaded
/// past its cores last milliseconds each, so processes that can force their buffers do not pace.
pub const SEND_RATE_LIMIT_BYTES_PER_S: usize = 1 << 30;

/// Below this kernel ceiling, a burst of one or two images overflows our receive sockets.
pub const MIN_USEFUL_RMEM_MAX_BYTES: usize = 4 * 1024 * 1024;

/// Set to `1` to leave every socket buffer at the OS default (no SO_RCVBUF/SO_SNDBUF request,
/// no SO_RCVBUFFORCE): how a process without CAP_NET_ADMIN on a stock kernel runs.
pub const OS_SOCKET_BUFFERS_ENV: &str = "TWINLOOP_DDS_OS_SOCKET_BUFFERS";

/// Set to `1` to keep RustDDS's user-traffic multicast listener (its default).
pub const USER_MULTICAST_ENV: &str = "TWINLOOP_DDS_USER_MULTICAST";

/// RTPS well-known user-traffic multicast port (RTPS 2.5, 9.6.2.3: PB + DG * domain + d2,
/// with PB = 7400, DG = 250, d2 = 1).
pub fn user_multicast_port(domain_id: u16) -> Option<u16> {
    let port = 7400u32 + 250 * u32::from(domain_id) + 1;
    u16::try_from(port).ok()
}

/// While alive, holds the user-traffic multicast port without SO_REUSEADDR, so the
/// participant built meanwhile fails to bind its user multicast listener (RustDDS logs a
/// warning and goes on without it) and therefore advertises no user multicast locator.
/// Dropped right after the participant is built, so other DDS processes on the host can use
/// the port. It cannot take the port if another process holds it for good (a RustDDS
/// application that is not twinloop, in the same domain, on the same host): then the
/// participant keeps multicast and [`UserMulticastGuard::acquire`] says so.
pub struct UserMulticastGuard {
    _socket: UdpSocket,
}

impl UserMulticastGuard {
    /// Tries for up to `wait` (another twinloop process may be building its participant and
    /// holding the port for a moment). `Err` explains why the port could not be held.
    pub fn acquire(domain_id: u16, wait: Duration) -> Result<Self, String> {
        let port = user_multicast_port(domain_id)
            .ok_or_else(|| format!("domain {domain_id} has no valid user multicast port"))?;
        let deadline = Instant::now() + wait;
        loop {
            match UdpSocket::bind(("0.0.0.0", port)) {
                Ok(socket) => return Ok(Self { _socket: socket }),
                Err(e)
                    if e.kind() == std::io::ErrorKind::AddrInUse && Instant::now() < deadline =>
                {
                    std::thread::sleep(Duration::from_millis(25));
                }
                Err(e) => return Err(format!("UDP port {port} is held by another process: {e}")),
            }
        }
    }
}

/// What [`participant`] decided, for the node to log.
#[derive(Debug, Default)]
pub struct TransportReport {
    /// Warnings a user should see (degraded large-message delivery and why).
    pub warnings: Vec<String>,
}

/// Reads a sysctl value in bytes (Linux); `None` elsewhere or when unreadable.
fn sysctl_bytes(path: &str) -> Option<usize> {
    std::fs::read_to_string(path).ok()?.trim().parse().ok()
}

/// Builds the process's DDS participant for `domain_id` with the settings above.
pub fn participant(
    domain_id: u16,
) -> Result<(DomainParticipant, TransportReport), rustdds::dds::CreateError> {
    let mut report = TransportReport::default();
    let keep_multicast = std::env::var(USER_MULTICAST_ENV).is_ok_and(|v| v.trim() == "1");
    let guard = if keep_multicast {
        None
    } else {
        match UserMulticastGuard::acquire(domain_id, Duration::from_secs(2)) {
            Ok(g) => Some(g),
            Err(why) => {
                report.warnings.push(format!(
                    "DDS user-traffic multicast stays on ({why}): reliable large messages from \
                     Fast DDS publishers may stall at high rates"
                ));
                None
            }
        }
    };
    let os_buffers = std::env::var(OS_SOCKET_BUFFERS_ENV).is_ok_and(|v| v.trim() == "1");
    // Receive threads and pacing are for small buffers: with raised ones the kernel covers the
    // event loop's work, the threads' extra wake-ups cost a 2-core host CPU its real-time peers
    // need, and paced sleeps cost a loaded host dearly (see SEND_RATE_LIMIT_BYTES_PER_S).
    // twinloop peers on this host have what this process has.
    let force = !os_buffers && udp_sockets::can_force_receive_buffers();
    let sockets_before = udp_sockets::open_fds();
    let request = if os_buffers { 0 } else { SOCKET_BUFFER_BYTES };
    let dp = DomainParticipantBuilder::new(domain_id)
        .socket_receive_buffer_size(request)
        .socket_send_buffer_size(request)
        .receive_thread_queue_bytes(if force {
            0
        } else {
            forced_receive_buffer_bytes()
        })
        .send_rate_limit(if force {
            0
        } else {
            SEND_RATE_LIMIT_BYTES_PER_S
        })
        .build()?;
    drop(guard);
    // The participant's sockets are the UDP sockets that appeared during build().
    let forced =
        force && udp_sockets::force_receive_buffers(&sockets_before, forced_receive_buffer_bytes());
    if let Some(max) = sysctl_bytes("/proc/sys/net/core/rmem_max") {
        if max < MIN_USEFUL_RMEM_MAX_BYTES && !forced && !os_buffers {
            report.warnings.push(format!(
                "net.core.rmem_max is {max} bytes: UDP receive buffers are clamped to it, and \
                 on a loaded host large messages (images) will be lost; raise it with \
                 `sudo sysctl -w net.core.rmem_max={MIN_USEFUL_RMEM_MAX_BYTES}`"
            ));
        }
    }
    Ok((dp, report))
}

/// Raising the receive buffers of the participant's sockets past `net.core.rmem_max`.
#[cfg(all(
    target_os = "linux",
    not(any(target_arch = "mips", target_arch = "mips64"))
))]
mod udp_sockets {
    use std::collections::BTreeSet;
    use std::ffi::{c_int, c_void};

    const SOL_SOCKET: c_int = 1;
    const SO_TYPE: c_int = 3;
    const SO_PROTOCOL: c_int = 38;
    #[cfg(test)]
    pub const SO_RCVBUF: c_int = 8;
    const SO_RCVBUFFORCE: c_int = 33;
    const SOCK_DGRAM: c_int = 2;
    const IPPROTO_UDP: c_int = 17;

    extern "C" {
        fn getsockopt(
            fd: c_int,
            level: c_int,
            name: c_int,
            val: *mut c_void,
            len: *mut u32,
        ) -> c_int;
        fn setsockopt(fd: c_int, level: c_int, name: c_int, val: *const c_void, len: u32) -> c_int;
    }

    /// Whether this process may set SO_RCVBUFFORCE (CAP_NET_ADMIN), tried on a socket of its own.
    pub fn can_force_receive_buffers() -> bool {
        use std::os::fd::AsRawFd;
        std::net::UdpSocket::bind(("127.0.0.1", 0))
            .is_ok_and(|probe| set_receive_buffer_force(probe.as_raw_fd(), 1 << 20))
    }

    /// SO_RCVBUFFORCE to `bytes` on `fd`; false where the process may not (no CAP_NET_ADMIN).
    fn set_receive_buffer_force(fd: c_int, bytes: usize) -> bool {
        let v = c_int::try_from(bytes).unwrap_or(c_int::MAX);
        // SAFETY: v outlives the call and its size is passed.
        let rc = unsafe {
            setsockopt(
                fd,
                SOL_SOCKET,
                SO_RCVBUFFORCE,
                (&v as *const c_int).cast(),
                std::mem::size_of::<c_int>() as u32,
            )
        };
        rc == 0
    }

    /// The process's open file descriptors.
    pub fn open_fds() -> BTreeSet<c_int> {
        std::fs::read_dir("/proc/self/fd")
            .map(|dir| {
                dir.filter_map(|e| e.ok()?.file_name().to_str()?.parse().ok())
                    .collect()
            })
            .unwrap_or_default()
    }

    pub fn int_option(fd: c_int, name: c_int) -> Option<c_int> {
        let mut v: c_int = 0;
        let mut len = std::mem::size_of::<c_int>() as u32;
        // SAFETY: v and len are valid for writes of the sizes given; a closed or non-socket fd
        // only makes the call fail.
        let rc = unsafe {
            getsockopt(
                fd,
                SOL_SOCKET,
                name,
                (&mut v as *mut c_int).cast(),
                &mut len,
            )
        };
        (rc == 0).then_some(v)
    }

    /// SO_RCVBUFFORCE on every UDP socket opened since `before`; true if it took on all of
    /// them (false without CAP_NET_ADMIN, or with no new socket).
    pub fn force_receive_buffers(before: &BTreeSet<c_int>, bytes: usize) -> bool {
        let mut any = false;
        for fd in open_fds().difference(before).copied() {
            if int_option(fd, SO_TYPE) != Some(SOCK_DGRAM)
                || int_option(fd, SO_PROTOCOL) != Some(IPPROTO_UDP)
            {
                continue;
            }
            if !set_receive_buffer_force(fd, bytes) {
                return false;
            }
            any = true;
        }
        any
    }
}

#[cfg(not(all(
    target_os = "linux",
    not(any(target_arch = "mips", target_arch = "mips64"))
)))]
mod udp_sockets {
    pub fn open_fds() -> std::collections::BTreeSet<i32> {
        Default::default()
    }
    pub fn force_receive_buffers(_: &std::collections::BTreeSet<i32>, _: usize) -> bool {
        false
    }
    pub fn can_force_receive_buffers() -> bool {
        false
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn well_known_ports() {
        assert_eq!(user_multicast_port(0), Some(7401));
        assert_eq!(user_multicast_port(1), Some(7651));
        assert_eq!(user_multicast_port(232), Some(65401));
        assert_eq!(user_multicast_port(u16::MAX), None);
    }

    #[test]
    #[cfg(target_os = "linux")]
    fn forced_receive_buffer_applies_to_new_udp_sockets_only() {
        use std::os::fd::AsRawFd;
        // Other tests open sockets in parallel threads: the sets are built around this test's
        // own sockets, so what they do cannot change the outcome here.
        let new = UdpSocket::bind(("127.0.0.1", 0)).expect("bind");
        let mut before = udp_sockets::open_fds();
        before.remove(&new.as_raw_fd());
        // Succeeds only with CAP_NET_ADMIN in the initial namespace; then the kernel reports
        // twice the size asked for, above any rmem_max clamp.
        if udp_sockets::force_receive_buffers(&before, 16 << 20) {
            let got = udp_sockets::int_option(new.as_raw_fd(), udp_sockets::SO_RCVBUF);
            assert!(got.is_some_and(|b| b >= 32 << 20), "{got:?}");
        }
        let old = UdpSocket::bind(("127.0.0.1", 0)).expect("bind");
        let default = udp_sockets::int_option(old.as_raw_fd(), udp_sockets::SO_RCVBUF);
        udp_sockets::force_receive_buffers(&udp_sockets::open_fds(), 1 << 20);
        assert_eq!(
            udp_sockets::int_option(old.as_raw_fd(), udp_sockets::SO_RCVBUF),
            default
        );
    }

    #[test]
    fn guard_is_exclusive_while_held_and_released_on_drop() {
        // Domain 200's user multicast port: unlikely to be used on a build machine.
        let g = UserMulticastGuard::acquire(200, Duration::ZERO).expect("port free");
        assert!(UserMulticastGuard::acquire(200, Duration::ZERO).is_err());
        drop(g);
        assert!(UserMulticastGuard::acquire(200, Duration::from_millis(100)).is_ok());
    }
}
