/// mimalloc gives memory back to the system after a burst of large scenes (measured in
/// BENCHMARKS.md, "Memory"); glibc's malloc kept most of it.
#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;

/// mimalloc's options by their number in `mimalloc.h`'s `mi_option_e` (the same in its v2
/// and v3; the Rust binding names neither).
const ARENA_EAGER_COMMIT: libmimalloc_sys::mi_option_t = 4;
const PURGE_DELAY: libmimalloc_sys::mi_option_t = 15;

fn main() {
    // Freed memory goes back to the system at once, not after mimalloc's 10 ms, and arenas
    // made from here on are committed as they are used: loading a scene frees its file and
    // its description while the tree's build allocates, and with the delay both were
    // resident at the peak (the 1M-triangle view of `bench/render-path.sh`: a peak of
    // 253–282 MB, 205 MB with these).
    // SAFETY: setting an option is a store mimalloc reads when it next needs it.
    unsafe {
        libmimalloc_sys::mi_option_set(PURGE_DELAY, 0);
        libmimalloc_sys::mi_option_set(ARENA_EAGER_COMMIT, 0);
    }
    std::process::exit(raytree::cli::main());
}
