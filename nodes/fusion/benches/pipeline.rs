fn main() {} // placeholder: replace with the real bench
