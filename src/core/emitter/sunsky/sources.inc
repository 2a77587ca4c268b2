// Further sunsky/ sources, compiled through envmap.cpp (see the note there).
#include "core/emitter/sunsky/hosek_wilkie.cpp"
#include "core/emitter/sunsky/preetham_sun.cpp"
#include "core/emitter/sunsky/solar_position.cpp"
#include "core/emitter/sunsky/sunsky.cpp"
