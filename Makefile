# Installs the tools with their man pages and shell completions:
#   make install PREFIX=$HOME/.local      binaries in PREFIX/bin, pages in
#                                         PREFIX/share/man/man1, completions for bash,
#                                         zsh and fish under PREFIX/share
#   make uninstall PREFIX=…
# The pages and completions are generated (cargo xtask man, cargo xtask completions)
# and committed; a test fails when they are stale.
PREFIX ?= /usr/local
BINDIR ?= $(PREFIX)/bin
MANDIR ?= $(PREFIX)/share/man/man1
BASHDIR ?= $(PREFIX)/share/bash-completion/completions
ZSHDIR ?= $(PREFIX)/share/zsh/site-functions
FISHDIR ?= $(PREFIX)/share/fish/vendor_completions.d
TOOLS := $(patsubst src/bin/%.rs,%,$(wildcard src/bin/*.rs))

.PHONY: build install uninstall

build:
	cargo build --locked --release --bins

install: build
	install -d $(DESTDIR)$(BINDIR) $(DESTDIR)$(MANDIR) $(DESTDIR)$(BASHDIR) $(DESTDIR)$(ZSHDIR) $(DESTDIR)$(FISHDIR)
	install -m 755 $(TOOLS:%=target/release/%) $(DESTDIR)$(BINDIR)
	install -m 644 man/*.1 $(DESTDIR)$(MANDIR)
	install -m 644 completions/bash/* $(DESTDIR)$(BASHDIR)
	install -m 644 completions/zsh/* $(DESTDIR)$(ZSHDIR)
	install -m 644 completions/fish/* $(DESTDIR)$(FISHDIR)
	@du -shc $(TOOLS:%=$(DESTDIR)$(BINDIR)/%) | tail -1 | sed 's/total/in the binaries/'

uninstall:
	rm -f $(TOOLS:%=$(DESTDIR)$(BINDIR)/%) $(patsubst man/%,$(DESTDIR)$(MANDIR)/%,$(wildcard man/*.1))
	rm -f $(patsubst completions/bash/%,$(DESTDIR)$(BASHDIR)/%,$(wildcard completions/bash/*))
	rm -f $(patsubst completions/zsh/%,$(DESTDIR)$(ZSHDIR)/%,$(wildcard completions/zsh/*))
	rm -f $(patsubst completions/fish/%,$(DESTDIR)$(FISHDIR)/%,$(wildcard completions/fish/*))
