#pragma once
// NumPy views of the library's own buffers: no copy, read-only (the search's pyramid and device
// buffers were built from them), each keeping its owner alive through the array's base.
#include <cstddef>
#include <vector>

#include <pybind11/numpy.h>

namespace occam::python {

// A read-only view of `count` records of `record_bytes` each, starting at `first`: `inner` the
// shape of one record's field (empty for a scalar), laid out contiguously.
template <typename T>
pybind11::array record_view(pybind11::handle owner, const T* first, size_t count,
                            size_t record_bytes, std::vector<pybind11::ssize_t> inner = {}) {
  std::vector<pybind11::ssize_t> shape{pybind11::ssize_t(count)};
  std::vector<pybind11::ssize_t> strides{pybind11::ssize_t(record_bytes)};
  pybind11::ssize_t step = sizeof(T);
  for (auto it = inner.rbegin(); it != inner.rend(); ++it) {
    strides.insert(strides.begin() + 1, step);
    step *= *it;
  }
  shape.insert(shape.end(), inner.begin(), inner.end());
  pybind11::array view(pybind11::dtype::of<T>(), shape, strides, first, owner);
  view.attr("setflags")(pybind11::arg("write") = false);
  return view;
}

// A read-only view of an image of `height` x `width` texels of `channels` values each (1: no
// channel axis).
template <typename T>
pybind11::array image_view(pybind11::handle owner, const T* data, int width, int height,
                           int channels = 1) {
  std::vector<pybind11::ssize_t> shape{height, width};
  if (channels > 1) shape.push_back(channels);
  std::vector<pybind11::ssize_t> strides;
  pybind11::ssize_t step = sizeof(T);
  for (auto it = shape.rbegin(); it != shape.rend(); ++it) {
    strides.insert(strides.begin(), step);
    step *= *it;
  }
  pybind11::array view(pybind11::dtype::of<T>(), shape, strides, data, owner);
  view.attr("setflags")(pybind11::arg("write") = false);
  return view;
}

}  // namespace occam::python
