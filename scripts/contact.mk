# Flange contact on the flexible track (issue #16; README "Flange contact on the flexible
# track"), included by scripts/figures.mk: analyses/contact-r1500.ini on the ballasted
# track with structure.coupling = contact, and the same on straight track
# (-s track.radius=0) -> simulate histories in $(FIGDIR) -> plots/contact_curve and the
# README table (scripts/contact_table.sh, make readme).  About 3 s of CPU a run.
CONTACT_TRACK := data/tracks/ballasted-zhai2004.ini
CONTACT_TSV   := $(FIGDIR)/contact_r1500.tsv $(FIGDIR)/contact_straight.tsv
FIGURES += $(PLOTDIR)/contact_curve.$(FORMAT)
REPORTS += $(FIGDIR)/contact_table.md

$(FIGDIR)/contact_r1500.tsv: analyses/contact-r1500.ini $(CONTACT_TRACK) $(BINDIR)/simulate
	@mkdir -p $(@D)
	$(BINDIR)/simulate -p $(CONTACT_TRACK) -p $< --quiet -o $@ 2> $(@:.tsv=.flags) || { cat $(@:.tsv=.flags); exit 1; }
$(FIGDIR)/contact_straight.tsv: analyses/contact-r1500.ini $(CONTACT_TRACK) $(BINDIR)/simulate
	@mkdir -p $(@D)
	$(BINDIR)/simulate -p $(CONTACT_TRACK) -p $< -s track.radius=0 --quiet -o $@
$(FIGDIR)/contact_table.md: scripts/contact_table.sh $(CONTACT_TSV) $(BINDIR)/simulate
	sh scripts/contact_table.sh $(BINDIR) $(FIGDIR) > $@.tmp && mv $@.tmp $@

$(PLOTDIR)/contact_curve.$(FORMAT): scripts/contact_curve.gp scripts/style.gp $(CONTACT_TSV)
	$(call plot,$<,$@)
