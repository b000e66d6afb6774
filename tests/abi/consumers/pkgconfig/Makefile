# SPDX-License-Identifier: MIT
# Consumer (1): plain make + pkg-config, as a user would build against an installed quatcalc.
CC ?= cc
QC_CFLAGS := $(shell pkg-config --cflags quatcalc)
QC_LIBS := $(shell pkg-config --libs quatcalc)

consumer: main.c
	$(CC) -std=c99 -Wall -Wextra -Werror $(CFLAGS) $(QC_CFLAGS) -o $@ main.c $(LDFLAGS) $(QC_LIBS) -lm

clean:
	rm -f consumer
