#!/bin/sh
# Stands in for a Catch test executable whose second test name holds a ';'.
printf '%s\n' "a plain name" "a name; with a semicolon"
