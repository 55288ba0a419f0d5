# Copies a generated fixed-point model (firmware/generated/<robot>/<robot>_model_fx.cpp)
# without the definitions of the public functions the detector does not call: their static
# parts are then unreferenced, and the compiler discards them unoptimised. The MCU image
# links three of the model's ten functions (detector/model_binding.hpp: observer_terms_fx,
# inverse_dynamics_fx, model_band_fx); compiling the other seven (the regressors: 26 000
# of the file's 33 000 lines) at -O2 tripled each image's build time (docs/mcu.md).
# Every kept line is unchanged, so the code compiled is the generated code; a function
# dropped but called fails the link.
#   awk -v keep="observer_terms_fx inverse_dynamics_fx model_band_fx" -v out=OUT.cpp -f keep_model_functions.awk IN.cpp
# The generator writes each public function as "void name(...) {" at column 0, ending with
# "}" alone on a line (codegen/emit/).
BEGIN {
  n = split(keep, names, " ")
  for (i = 1; i <= n; ++i) wanted[names[i]] = 1
  skipping = 0
}
/^void [A-Za-z0-9_]+\(/ {
  name = $2
  sub(/\(.*/, "", name)
  if (!(name in wanted)) skipping = 1
}
{
  if (!skipping) print > out
  else if ($0 == "}") skipping = 0
}
