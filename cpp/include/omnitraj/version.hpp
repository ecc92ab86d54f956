#pragma once

/// The library's version; CMake's project(VERSION) writes the numbers into version_config.hpp.
#include <omnitraj/version_config.hpp>
