#include "core/chart.hpp"

#include <algorithm>

namespace fa {

int Chart::num_input_faces() const {
  return static_cast<int>(std::count_if(face_source.begin(), face_source.end(), [](int f) { return f >= 0; }));
}

}  // namespace fa
