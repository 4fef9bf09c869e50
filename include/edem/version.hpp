// SPDX-License-Identifier: MIT
#pragma once

/// edem's version. CMakeLists.txt reads these three lines, so this file is the one place
/// the version is written.
#define EDEM_VERSION_MAJOR 0
#define EDEM_VERSION_MINOR 1
#define EDEM_VERSION_PATCH 0

namespace edem {
inline constexpr int version_major = EDEM_VERSION_MAJOR;
inline constexpr int version_minor = EDEM_VERSION_MINOR;
inline constexpr int version_patch = EDEM_VERSION_PATCH;
}  // namespace edem
