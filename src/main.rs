/// mimalloc gives memory back to the system after a burst of large scenes (measured in
/// BENCHMARKS.md, "Memory"); glibc's malloc kept most of it.
#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;

fn main() {
    std::process::exit(raytree::cli::main());
}
