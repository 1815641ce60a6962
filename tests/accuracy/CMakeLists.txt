# The accuracy table of issue 9 (a separate executable run by CTest); filled in by that work.
