/* SPDX-License-Identifier: GPL-3.0-or-later */
/// @file
/// Declaration macros of the public API. The library is built with
/// -fvisibility=hidden: a function is exported if and only if its
/// declaration in include/ridecomfort/ starts with RC_API (the `api` test
/// checks this with `nm -D`). Every public header wraps its declarations
/// in RC_BEGIN_DECLS / RC_END_DECLS so that C++ can include it.
#ifndef RIDECOMFORT_API_H
#define RIDECOMFORT_API_H

#if defined(__GNUC__) || defined(__clang__)
/// Marks a declaration as part of the exported API of libridecomfort.
#define RC_API __attribute__((visibility("default")))
#else
/// Empty for compilers without symbol visibility.
#define RC_API
#endif

#ifdef __cplusplus
#define RC_BEGIN_DECLS extern "C" {
#define RC_END_DECLS }
#else
/// Opens a C-linkage block in C++ (empty in C).
#define RC_BEGIN_DECLS
/// Closes the block opened by RC_BEGIN_DECLS.
#define RC_END_DECLS
#endif

#endif
