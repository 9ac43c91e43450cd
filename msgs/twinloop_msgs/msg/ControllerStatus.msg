# What the controller is doing (/controller/status, latched; on a change and once a second).
builtin_interfaces/Time stamp
# commanding | holding | idle | disabled | halted
string state
# Why it holds, idles or halted (empty while commanding).
string reason
