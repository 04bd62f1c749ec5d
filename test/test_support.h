// Minimal checking macros shared by every test program of the repository (test/, support/test/,
// tools/test/): a failed check prints where and why and makes the test fail; the program returns
// nonlocal_test_result().
#ifndef CGAL_NONLOCAL_SMOOTHING_TEST_SUPPORT_H
#define CGAL_NONLOCAL_SMOOTHING_TEST_SUPPORT_H

#include <cmath>
#include <cstdlib>
#include <iostream>

inline int& nonlocal_test_failures() { static int n = 0; return n; }

#define NL_CHECK(cond)                                                                       \
  do {                                                                                       \
    if(!(cond)) {                                                                            \
      std::cerr << __FILE__ << ":" << __LINE__ << ": check failed: " #cond << std::endl;     \
      ++nonlocal_test_failures();                                                            \
    }                                                                                        \
  } while(false)

#define NL_CHECK_NEAR(a, b, tol)                                                             \
  do {                                                                                       \
    const double nl_a = (a), nl_b = (b);                                                     \
    if(!(std::abs(nl_a - nl_b) <= (tol))) {                                                  \
      std::cerr << __FILE__ << ":" << __LINE__ << ": " #a " = " << nl_a << " vs " #b " = "   \
                << nl_b << " (tolerance " << (tol) << ")" << std::endl;                      \
      ++nonlocal_test_failures();                                                            \
    }                                                                                        \
  } while(false)

#define NL_CHECK_THROWS(expr)                                                                \
  do {                                                                                       \
    bool nl_thrown = false;                                                                  \
    try { expr; } catch(const std::exception& e) {                                           \
      nl_thrown = true; std::cout << "  expected error: " << e.what() << std::endl; }        \
    if(!nl_thrown) {                                                                         \
      std::cerr << __FILE__ << ":" << __LINE__ << ": no exception from " #expr << std::endl; \
      ++nonlocal_test_failures();                                                            \
    }                                                                                        \
  } while(false)

// Relative tolerance: |a - b| <= rel |b|.
#define NL_CHECK_CLOSE(a, b, rel)                                                            \
  do {                                                                                       \
    const double nl_a = (a), nl_b = (b);                                                     \
    if(!(std::abs(nl_a - nl_b) <= (rel) * (std::abs(nl_b) + 1e-300))) {                      \
      std::cerr << __FILE__ << ":" << __LINE__ << ": " #a " = " << nl_a << " vs " #b " = "   \
                << nl_b << " (relative tolerance " << (rel) << ")" << std::endl;             \
      ++nonlocal_test_failures();                                                            \
    }                                                                                        \
  } while(false)

// The expression must throw an Exception (or a class derived from it).
#define NL_CHECK_THROWS_AS(expr, Exception)                                                  \
  do {                                                                                       \
    bool nl_thrown = false;                                                                  \
    try { (void)(expr); } catch(const Exception&) { nl_thrown = true; }                      \
    if(!nl_thrown) {                                                                         \
      std::cerr << __FILE__ << ":" << __LINE__ << ": expected " #Exception " from " #expr    \
                << std::endl;                                                                \
      ++nonlocal_test_failures();                                                            \
    }                                                                                        \
  } while(false)

inline int nonlocal_test_result()
{
  if(nonlocal_test_failures() == 0)
    std::cout << "all checks passed" << std::endl;
  else
    std::cerr << nonlocal_test_failures() << " check(s) failed" << std::endl;
  return nonlocal_test_failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

#endif
