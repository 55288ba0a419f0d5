// Must NOT compile with -mgeneral-regs-only: proves that the integer-only check above
// would catch floating point (ctest entry integer_only_flag_rejects_floating_point).
double uses_floating_point(double x) { return x * 0.5; }
