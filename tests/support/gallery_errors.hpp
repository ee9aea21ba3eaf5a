// The kind of GalleryError a call throws, for the gallery store tests; a call that throws none
// fails the test.
#pragma once

#include <minder/server/gallery/gallery.hpp>

#include <gtest/gtest.h>

#include <functional>

namespace minder::test {

inline server::gallery::GalleryError::Kind gallery_error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const server::gallery::GalleryError& e) {
    return e.kind;
  }
  ADD_FAILURE() << "no GalleryError thrown";
  return server::gallery::GalleryError::Kind::storage;
}

}  // namespace minder::test
