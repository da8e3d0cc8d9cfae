//! The walks' LIFO of deferred children. Unsafe in one place: reading back an entry of the
//! uninitialised array that `push` wrote.
#![allow(unsafe_code)]

use super::W;
use crate::accel::bvh::MAX_DEPTH;
use std::mem::MaybeUninit;

/// Entries a walk can defer at most: W − 1 a level, on a path of at most `MAX_DEPTH` wide
/// nodes (the binary tree has fewer levels, and each wide node's children lie at least one
/// binary level below it).
const CAPACITY: usize = (W - 1) * MAX_DEPTH;

/// A LIFO of deferred children in an array on the walk's own stack frame, left uninitialised
/// when it is made (a filled one was 2% of a sphereflake's instructions), and with no second
/// store to spill to: a `SmallVec` with a heap behind its 64 entries checked which of the
/// two it was in at every push and pop. Its bound holds for every tree the builder makes: a
/// push beyond it is a broken invariant, and panics rather than writing out of bounds.
pub(super) struct Stack<T: Copy> {
    len: usize,
    items: [MaybeUninit<T>; CAPACITY],
}

impl<T: Copy> Stack<T> {
    #[inline(always)]
    pub(super) fn new() -> Self {
        Stack {
            len: 0,
            items: [const { MaybeUninit::uninit() }; CAPACITY],
        }
    }

    #[inline(always)]
    pub(super) fn push(&mut self, v: T) {
        self.items[self.len].write(v);
        self.len += 1;
    }

    #[inline(always)]
    pub(super) fn pop(&mut self) -> Option<T> {
        self.len = self.len.checked_sub(1)?;
        // SAFETY: the entries below the old `len` were written by `push`, and this one is
        // read once: `len` is now below it.
        Some(unsafe { self.items[self.len].assume_init() })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn it_is_last_in_first_out_to_its_capacity() {
        let mut s = Stack::new();
        for round in 0..2 {
            for i in 0..CAPACITY {
                s.push((i + round) as u32);
            }
            for i in (0..CAPACITY).rev() {
                assert_eq!(s.pop(), Some((i + round) as u32));
            }
            assert_eq!(s.pop(), None);
        }
        s.push(7);
        s.push(8);
        assert_eq!(s.pop(), Some(8));
        s.push(9);
        assert_eq!((s.pop(), s.pop(), s.pop()), (Some(9), Some(7), None));
    }
}
