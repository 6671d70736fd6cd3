// The sanitizers' settings of every fuzz target (still overridable by ASAN_OPTIONS).
//
// quarantine_size_mb: ASan keeps freed memory out of reuse to catch use-after-free; with the
// default 256 MB every allocation of an execution lands on pages not touched for a long time, and
// on this kind of virtual machine a page fault costs about 20 us: profiling a 500-byte content case
// found 27 faults and ~60 % of its time in them. 16 MB still holds the frees of the last several
// hundred executions (an execution frees well under 100 kB), so a use after free within one
// execution is still caught.
extern "C" const char* __asan_default_options() { return "quarantine_size_mb=16"; }
