# Which policy runs (/policy/info, latched): a bag records it and `twinloop replay` loads it.
# The manifest's name.
string name
# expert | onnx
string kind
# The package directory as the policy parameter names it.
string package
# FNV-1a 64 of policy.toml and the model file, hex: the same name can hold other weights.
string digest
