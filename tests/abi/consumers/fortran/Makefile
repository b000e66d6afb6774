# SPDX-License-Identifier: MIT
# Consumer (5): a Fortran program built by make with pkg-config (quatcalc-fortran.pc).
# PCFLAGS=--static for a static quatcalc; RPATH= when the library is in a system directory.
FC ?= gfortran
PCFLAGS ?=
QC_FFLAGS := $(shell pkg-config $(PCFLAGS) --cflags quatcalc-fortran)
QC_LIBS := $(shell pkg-config $(PCFLAGS) --libs quatcalc-fortran)
RPATH ?= -Wl,-rpath,$(shell pkg-config --variable=libdir quatcalc-fortran)

consumer: main.f90
	$(FC) -Wall -Werror $(FFLAGS) $(QC_FFLAGS) -o $@ main.f90 $(LDFLAGS) $(QC_LIBS) $(RPATH)

clean:
	rm -f consumer *.mod
