// Positive control of check_can_mcu.cmake: a double division compiles into a call to
// libgcc's __aeabi_ddiv under the soft-float ABI, which the check must reject.
double scale_for_mcu_check(double a, double b) { return a / b; }
