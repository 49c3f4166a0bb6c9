#pragma once

#include <string>

namespace fa {

//! Makes each call into the BLAS run on its calling thread, for the whole process: the first call
//! does it, concurrent ones wait for it, later ones return.
//!
//! The BLAS is the system's libblas.so.3 (cmake/ceres_blas.cmake); where that is OpenBLAS, each
//! large call otherwise runs on a pool of OpenBLAS's own threads. The pipeline already unfolds
//! charts on every core: the pool queues two charts' calls behind each other, and a factor's
//! rounding comes to depend on the pool's size (kitten ×4 with two OpenBLAS threads: 1.35 times
//! slower than with one, and other bytes). Serial BLAS libraries (the reference one, Debian's
//! ATLAS) are left as they are.
void make_blas_serial();

//! The file of the library whose dgemm the process calls (symbolic links resolved), or "unknown".
//! The factorizations' speed, and their last bits, depend on it.
std::string blas_library();

}  // namespace fa
