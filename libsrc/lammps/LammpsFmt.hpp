// Include before any LAMMPS header: the one declaration that lets Debian's LAMMPS 20220106
// headers compile against fmt 9 (libfmt-dev).
#pragma once

#include <fmt/format.h>

// The 2022 headers (error.h, utils.h) name fmt::make_args_checked in their variadic templates;
// fmt 9 removed it. Declared only, never defined: those templates format with the fmt bundled
// inside liblammps.so (fmt::v7), which cannot link against fmt 9, so pendular's styles call the
// exported std::string overloads (error->all(FLERR, std::string), utils::logmesg(lmp, string))
// and a call of a variadic overload fails at link time instead of misbehaving.
namespace fmt {
template <typename... Args, typename S>
auto make_args_checked(const S& format, const Args&... args)
    -> format_arg_store<format_context, remove_cvref_t<Args>...>;
}  // namespace fmt
