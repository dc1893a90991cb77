# The perceptron, its Levenberg-Marquardt trainer and its file format, apart from the
# plugin so that the tests and the benchmark exercise them directly; the plugin
# (plugins/affordance_mlp) adds the affordance wiring.
irl_add_plugin_library(mlp
                       SOURCES mlp.cpp levenberg_marquardt.cpp schur_solve.cpp fixed_order.cpp
                               network_file.cpp
                       LIBRARIES Eigen3::Eigen fmt::fmt)

# The damped solve's factorisation (fixed_order.h) has an AVX2 path, picked at run time,
# that gives the baseline path's bits: only its own file is compiled with -mavx2 (never
# -mfma), and never merged into a unity build with the others.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  target_sources(irl_mlp PRIVATE fixed_order_avx2.cpp)
  set_source_files_properties(fixed_order_avx2.cpp PROPERTIES COMPILE_OPTIONS -mavx2
                              SKIP_UNITY_BUILD_INCLUSION ON)
  target_compile_definitions(irl_mlp PRIVATE IRL_MLP_AVX2_PATH)
endif()

# The damped solves are dense linear algebra (a 630 x 630 Cholesky factorisation per
# trial): with AVX2 and FMA (x86-64 CPUs since 2013) Eigen runs them about twice as
# fast as with x86-64's baseline SSE2 (docs/affordance.md). OFF by
# default: Eigen's AVX2 kernels fuse multiply-adds and sum in another order, so the
# trained network's weights (and the golden test's hashes) would depend on the
# machine the project was built on, and the binaries would not run on older CPUs.
# ON trades that identity for speed.
option(IRL_MLP_AVX2 "Compile the affordance network's training with AVX2 and FMA (other weights)" OFF)
include(CheckCXXSourceRuns)
set(CMAKE_REQUIRED_FLAGS "-mavx2 -mfma")
check_cxx_source_runs("#include <immintrin.h>
int main() { __m256d a = _mm256_set1_pd(1.0); a = _mm256_fmadd_pd(a, a, a);
             return _mm256_cvtsd_f64(a) == 2.0 ? 0 : 1; }" IRL_HAS_AVX2_FMA)
unset(CMAKE_REQUIRED_FLAGS)
if(IRL_MLP_AVX2 AND IRL_HAS_AVX2_FMA)
  # PUBLIC: every user of the library (plugin, tests, benchmark) compiles Eigen alike.
  target_compile_options(irl_mlp PUBLIC -mavx2 -mfma)
endif()
