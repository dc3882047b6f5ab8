# Helper of error_in_include.yaml (not a case): a bad value in an included file.
mpc:
  horizon: abc
