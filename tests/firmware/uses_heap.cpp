// Deliberately allocates: the symbol check of tests/firmware/check_firmware_symbols.cmake
// must find it (ctest firmware_symbol_check_detects_heap), or the check could not fail.
#include <memory>

int* allocates(int n) { return new int[static_cast<unsigned>(n)]; }
