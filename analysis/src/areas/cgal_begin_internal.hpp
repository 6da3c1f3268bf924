// SPDX-License-Identifier: MIT
// analysis/areas: exact plane geometry (CGAL): collision areas, mesh footprints, region outlines.
// Included right before CGAL headers in collmap's .cpp files (CGAL never reaches a public
// header), and matched by `#pragma GCC diagnostic pop` right after them.
// Exact numbers from Boost.Multiprecision instead of GMP/MPFR, so that the installed static
// library needs no GMP or MPFR symbol (tests/install/run_install_test.cmake checks this), and
// CGAL's own headers kept out of collmap's warning flags.
#ifndef CGAL_DISABLE_GMP
#define CGAL_DISABLE_GMP 1
#endif
#ifndef CGAL_NO_MPFR
#define CGAL_NO_MPFR 1
#endif
#undef CGAL_USE_GMPXX  // set by the CGAL::CGAL target
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wsign-conversion"
#pragma GCC diagnostic ignored "-Wold-style-cast"
#pragma GCC diagnostic ignored "-Wuseless-cast"
#pragma GCC diagnostic ignored "-Wnull-dereference"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wunused-parameter"
