#pragma once

namespace fa {
//! Registers every built-in plug-in (segmenters, metrics, parameterizers, optimizers, packers).
//! Call once before creating anything from a registry; calling again does nothing.
void register_builtin_plugins();
}  // namespace fa
