# SPDX-License-Identifier: MIT
# Consumer (1): plain make + pkg-config, as a user would build against an installed quatcalc.
# PCFLAGS=--static links a static libquatcalc.a (adds the .pc's Libs.private).
CC ?= cc
PCFLAGS ?=
QC_CFLAGS := $(shell pkg-config $(PCFLAGS) --cflags quatcalc)
QC_LIBS := $(shell pkg-config $(PCFLAGS) --libs quatcalc)

consumer: main.c
	$(CC) -std=c99 -Wall -Wextra -Werror $(CFLAGS) $(QC_CFLAGS) -o $@ main.c $(LDFLAGS) $(QC_LIBS) -lm

clean:
	rm -f consumer
