# common: what every layer shares and no layer owns — the error types and the validation helpers
# of the two-tier checks (docs/DESIGN.md), the always-armed invariant check (check.h),
# cooperative interruption, the forked process pool with its wire format, the thread map, and the
# small derivative-free optimiser. Depends on Eigen (Vector3d checks, wire vectors) only.
find_package(Threads REQUIRED)  # thread_map.h: std::async
quadcert_library(NAME quadcert_common DEPS Eigen3::Eigen Threads::Threads)
