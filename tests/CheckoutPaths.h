#pragma once

// Where the tests find the checkout's test data, their output folder and the built `llum`.
// Every test and benchmark source sees this header first (CMake's -include), and the paths
// themselves are defined in one generated source of the build folder (CheckoutPaths.cpp), so
// that no other compiled object holds a path of the checkout: ccache can then hand the objects
// of one clone to a clone in another folder (CI's clean clones).

// (At global scope, named for what they are: the tests' own namespaces stay theirs.)
extern const char* const llumCheckoutDataDir;
extern const char* const llumCheckoutOutDir;
extern const char* const llumCheckoutLlumBinary;

#define LLUM_TEST_DATA_DIR (::llumCheckoutDataDir)
#define LLUM_TEST_OUT_DIR (::llumCheckoutOutDir)
#define LLUM_BINARY (::llumCheckoutLlumBinary)
