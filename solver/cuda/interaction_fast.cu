// The interaction kernel of interaction.cu compiled with nvcc's --use_fast_math (set on this
// file in solver/CMakeLists.txt): approximate division, reciprocal and square root in the
// pair loop, denormals flushed to zero, as DualSPHysics builds its GPU code. Chosen by
// CudaOptions::fast_math; the gpu tests compare both versions with the CPU. The pair terms stay
// those of physics/sph_pair.hpp: only their floating-point instructions change.
#define WT_FAST_PAIRS 1
#include "interaction.cu"
