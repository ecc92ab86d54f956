#pragma once

/// The Ipopt engine (target omnitraj::omnitraj): Engine::ipopt, and Engine::automatic's fallback
/// and large problems. Every program that includes this header (<omnitraj/omnitraj.hpp> does) and
/// links omnitraj::omnitraj has the engine registered with solve() and Planner before main runs.

namespace omnitraj::detail {

/// Registers the Ipopt engine (idempotent, thread-safe); returns true.
bool register_ipopt_engine() noexcept;

/// Referenced from every translation unit that includes this header, which makes the linker take
/// the registration from the static library.
inline const bool ipopt_engine_registered = register_ipopt_engine();

}  // namespace omnitraj::detail
