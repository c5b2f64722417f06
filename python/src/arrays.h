// Read-only numpy views of the library's vectors: no copy, the array's base is the Python
// object that owns the vector, so the memory lives as long as the array.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstddef>
#include <vector>

namespace asip::python {

/// Distance in bytes from a to b.
inline std::ptrdiff_t ByteOffset(const void* a, const void* b) {
  return static_cast<const char*>(b) - static_cast<const char*>(a);
}

/// A read-only array of `shape` and byte `strides` over `data`, kept alive by `owner`.
template <typename T>
pybind11::array View(const T* data, std::vector<pybind11::ssize_t> shape,
                     std::vector<pybind11::ssize_t> strides, pybind11::handle owner) {
  pybind11::array a(pybind11::dtype::of<T>(), std::move(shape), std::move(strides), data, owner);
  a.attr("setflags")(pybind11::arg("write") = false);
  return a;
}

/// A new array of `shape` (one with 0 rows: the shape of an empty result).
template <typename T>
pybind11::array Empty(std::vector<pybind11::ssize_t> shape) {
  return pybind11::array_t<T>(std::move(shape));
}

/// The elements of `items` as the rows of an N x cols array of T: column c of row i is
/// column(items[i], c). When those columns are consecutive T's in memory (`consecutive`), the
/// array views them (row stride sizeof(Item)); otherwise the rows are copied.
template <typename T, typename Item, typename Column>
pybind11::array Rows(const std::vector<Item>& items, pybind11::ssize_t cols, Column&& column,
                     bool consecutive, pybind11::handle owner) {
  const auto n = static_cast<pybind11::ssize_t>(items.size());
  if (consecutive && n > 0) {
    return View<T>(&column(items[0], 0), {n, cols}, {sizeof(Item), sizeof(T)}, owner);
  }
  pybind11::array_t<T> copy(std::vector<pybind11::ssize_t>{n, cols});
  auto out = copy.template mutable_unchecked<2>();
  for (pybind11::ssize_t i = 0; i < n; ++i) {
    for (pybind11::ssize_t c = 0; c < cols; ++c) out(i, c) = column(items[i], c);
  }
  return copy;
}

/// True when column(item, c) for c = 0..cols-1 are consecutive T's in memory.
template <typename T, typename Item, typename Column>
bool Consecutive(const Item& item, pybind11::ssize_t cols, Column&& column) {
  for (pybind11::ssize_t c = 1; c < cols; ++c) {
    if (ByteOffset(&column(item, 0), &column(item, c)) !=
        c * static_cast<std::ptrdiff_t>(sizeof(T)))
      return false;
  }
  return true;
}

}  // namespace asip::python
