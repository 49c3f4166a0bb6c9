#pragma once

namespace fa {
//! Registers the stretch metrics of this folder (idempotent).
void register_metrics();
}  // namespace fa
