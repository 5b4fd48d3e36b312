#pragma once
// Test-only hooks of the CPU optimizer: they change how optimizers made afterwards work, so
// that tests can compare a path with the one it replaced. Programs never call them.
namespace fsot::cpu_testing {

// Every sampled target stored in a pool and worked in the threads' rounds (true), as before
// targets whose draws read no table were drawn where read and shared (false: the default).
void keep_target_pools(bool keep);

}  // namespace fsot::cpu_testing
