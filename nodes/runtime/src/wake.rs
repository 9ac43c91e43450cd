//! Waiting on subscriptions: a node loop that takes from its subscriptions waits in
//! [`Wake::wait`] instead of a fixed sleep, and wakes as soon as a watched one has data (the
//! subscription's mio readiness, which `take()` drains).

use rustdds::mio1::{event::Source, Events, Interest, Poll, Token};
use std::io;
use std::time::Duration;

pub struct Wake {
    poll: Poll,
    events: Events,
    watched: usize,
}

impl Wake {
    pub fn new() -> io::Result<Self> {
        Ok(Self {
            poll: Poll::new()?,
            events: Events::with_capacity(16),
            watched: 0,
        })
    }

    /// Wakes [`Wake::wait`] when `sub` (a `Subscription`) has data.
    pub fn watch(&mut self, sub: &mut impl Source) -> io::Result<()> {
        self.poll
            .registry()
            .register(sub, Token(self.watched), Interest::READABLE)?;
        self.watched += 1;
        Ok(())
    }

    /// Waits up to `timeout` (epoll counts whole milliseconds: rounded down, at least one) for
    /// data on a watched subscription; true when some came. An interrupted or failed wait
    /// returns false at once or after sleeping out the timeout, so a loop stays responsive.
    pub fn wait(&mut self, timeout: Duration) -> bool {
        let whole_ms = Duration::from_millis(timeout.as_millis().max(1) as u64);
        match self.poll.poll(&mut self.events, Some(whole_ms)) {
            Ok(()) => !self.events.is_empty(),
            Err(e) if e.kind() == io::ErrorKind::Interrupted => false,
            Err(_) => {
                std::thread::sleep(whole_ms);
                false
            }
        }
    }
}
