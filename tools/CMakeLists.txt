# thin command-line front ends over the engine
