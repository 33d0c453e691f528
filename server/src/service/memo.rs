//! Small in-memory caches of what is computed from inputs that never change under their key (a
//! vessel revision's static polar, a finished job's polar): the newest `capacity` entries.

use std::collections::VecDeque;
use std::sync::{Arc, Mutex};

pub struct Memo<V> {
    entries: Mutex<VecDeque<(String, Arc<V>)>>,
    capacity: usize,
}

impl<V> Memo<V> {
    pub fn new(capacity: usize) -> Memo<V> {
        Memo {
            entries: Mutex::new(VecDeque::new()),
            capacity: capacity.max(1),
        }
    }

    fn lock(&self) -> std::sync::MutexGuard<'_, VecDeque<(String, Arc<V>)>> {
        self.entries
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
    }

    pub fn get(&self, key: &str) -> Option<Arc<V>> {
        self.lock()
            .iter()
            .find(|(k, _)| k == key)
            .map(|(_, v)| v.clone())
    }

    /// Keeps `value` under `key` (dropping the oldest entry when full) and returns it.
    pub fn put(&self, key: String, value: V) -> Arc<V> {
        let value = Arc::new(value);
        let mut entries = self.lock();
        entries.retain(|(k, _)| *k != key);
        if entries.len() >= self.capacity {
            entries.pop_front();
        }
        entries.push_back((key, value.clone()));
        value
    }
}

#[cfg(test)]
mod tests {
    use super::Memo;

    #[test]
    fn keeps_the_newest_entries() {
        let memo = Memo::new(2);
        memo.put("a".into(), 1);
        memo.put("b".into(), 2);
        memo.put("c".into(), 3);
        assert_eq!(memo.get("a"), None);
        assert_eq!(memo.get("b").as_deref(), Some(&2));
        memo.put("b".into(), 4);
        assert_eq!(memo.get("b").as_deref(), Some(&4));
        assert_eq!(memo.get("c").as_deref(), Some(&3));
    }
}
