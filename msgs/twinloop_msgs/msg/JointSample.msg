# One joint state as a node took it: the header stamp and the positions by name.
builtin_interfaces/Time stamp
string[] name
float64[] position
