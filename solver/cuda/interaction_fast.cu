// The interaction kernel of interaction.cu compiled with nvcc's --use_fast_math (set on this
// file in solver/CMakeLists.txt): approximate division, reciprocal and square root in the
// pair loop, denormals flushed to zero. PERFORMANCE.md: 1.4x (2D) to 1.6x (3D) on an H100
// in another SPH code. Chosen by CudaOptions::fast_math; the gpu tests compare both
// versions with the CPU. The pair terms stay those of physics/sph_pair.hpp: only their
// floating-point instructions change.
#define WT_FAST_PAIRS 1
#include "interaction.cu"
