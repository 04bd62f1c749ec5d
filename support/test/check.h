// Minimal checks for the support tests: report every failure, exit status = failures.
#ifndef CGAL_NONLOCAL_SMOOTHING_SUPPORT_TEST_CHECK_H
#define CGAL_NONLOCAL_SMOOTHING_SUPPORT_TEST_CHECK_H

#include <cmath>
#include <iostream>

static int check_failures = 0;

#define CHECK(cond)                                                                     \
  do {                                                                                  \
    if(!(cond)) {                                                                       \
      ++check_failures;                                                                 \
      std::cerr << __FILE__ << ":" << __LINE__ << ": CHECK failed: " #cond << std::endl; \
    }                                                                                   \
  } while(false)

#define CHECK_CLOSE(a, b, rel)                                                          \
  do {                                                                                  \
    const double check_a_ = (a), check_b_ = (b);                                        \
    if(!(std::abs(check_a_ - check_b_) <= (rel) * (std::abs(check_b_) + 1e-300))) {    \
      ++check_failures;                                                                 \
      std::cerr << __FILE__ << ":" << __LINE__ << ": CHECK_CLOSE failed: " #a " = "     \
                << check_a_ << " vs " #b " = " << check_b_ << std::endl;                \
    }                                                                                   \
  } while(false)

#define CHECK_THROWS(expr, Exception)                                                   \
  do {                                                                                  \
    bool check_thrown_ = false;                                                         \
    try { (void)(expr); } catch(const Exception&) { check_thrown_ = true; }             \
    if(!check_thrown_) {                                                                \
      ++check_failures;                                                                 \
      std::cerr << __FILE__ << ":" << __LINE__ << ": expected " #Exception " from " #expr << std::endl; \
    }                                                                                   \
  } while(false)

#endif
