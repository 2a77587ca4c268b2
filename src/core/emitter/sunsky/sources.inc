// Further sunsky/ sources, compiled through envmap.cpp (see the note there).
