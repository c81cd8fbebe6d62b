# Figure pipeline, included by the Makefile: programs -> TSV in $(FIGDIR)
# -> gnuplot scripts in scripts/ -> plots/.  Every TSV and plot is written to a
# temporary and renamed, so an interrupted run leaves nothing half-written.
FORMAT  ?= png
# `make figures` runs independent rules FIGURE_JOBS at a time (the machine's
# cores); a -j on the command line takes precedence (make 4.3 keeps it).
FIGURE_JOBS ?= $(shell nproc 2>/dev/null || echo 2)
ifneq ($(filter figures,$(MAKECMDGOALS)),)
MAKEFLAGS += -j$(FIGURE_JOBS)
endif
GNUPLOT := gnuplot
PLOTDIR := plots

# $(call plot,script,output): run a gnuplot script with the data folder,
# output and terminal as variables.
define plot
	@mkdir -p $(PLOTDIR)
	$(GNUPLOT) -e "datadir='$(FIGDIR)'; out='$(2).tmp'; fmt='$(FORMAT)'" scripts/style.gp $(1) && mv $(2).tmp $(2)
endef

FIGURES := $(PLOTDIR)/fig12_single_vs_full.$(FORMAT) $(PLOTDIR)/rootlocus.$(FORMAT)
FIGURES += $(PLOTDIR)/contact_geometry.$(FORMAT) $(PLOTDIR)/contact_conicity.$(FORMAT)
FIGURES += $(PLOTDIR)/fig02_curvature.$(FORMAT) $(PLOTDIR)/fig03_cant.$(FORMAT) \
           $(PLOTDIR)/fig04_irregularity.$(FORMAT)


$(FIGDIR)/linbogie_fr.tsv: $(BINDIR)/linbogie
	@mkdir -p $(@D)
	$(BINDIR)/linbogie --fmin 0.1 --fmax 10 --nf 400 -o $@

$(FIGDIR)/linbogie_locus.tsv: $(BINDIR)/linbogie
	@mkdir -p $(@D)
	$(BINDIR)/linbogie --root-locus --vmin 50 --vmax 1500 --nv 146 -o $@

$(FIGDIR)/linbogie_crit.tsv: $(BINDIR)/linbogie
	@mkdir -p $(@D)
	$(BINDIR)/linbogie --critical-speed --vmin 20 --vmax 1500 -o $@

$(PLOTDIR)/fig12_single_vs_full.$(FORMAT): scripts/fig12_single_vs_full.gp scripts/style.gp $(FIGDIR)/linbogie_fr.tsv \
		$(FIGDIR)/sweep_case3-straight.tsv
	$(call plot,$<,$@)

$(PLOTDIR)/rootlocus.$(FORMAT): scripts/rootlocus.gp scripts/style.gp $(FIGDIR)/linbogie_locus.tsv $(FIGDIR)/linbogie_crit.tsv
	$(call plot,$<,$@)

# Track geometry and irregularity of the three cases of Table 1 (Figs 2-4).
TRACK_CASES := case1-r2000 case2-r5000 case3-straight
TRACK_TSV   := $(TRACK_CASES:%=$(FIGDIR)/trackgeom_%.tsv)

$(FIGDIR)/trackgeom_%.tsv: analyses/%.ini $(BINDIR)/trackgeom
	@mkdir -p $(@D)
	$(BINDIR)/trackgeom -p $< --ds 2 -o $@

$(PLOTDIR)/fig02_curvature.$(FORMAT): scripts/fig02_curvature.gp scripts/style.gp $(TRACK_TSV)
	$(call plot,$<,$@)

$(PLOTDIR)/fig03_cant.$(FORMAT): scripts/fig03_cant.gp scripts/style.gp $(TRACK_TSV)
	$(call plot,$<,$@)

# Normalised by the flange gap of the default wheelset's geometry table
# (contact --flange-gap; README "contact").
$(PLOTDIR)/fig04_irregularity.$(FORMAT): scripts/fig04_irregularity.gp scripts/style.gp \
		$(FIGDIR)/trackgeom_case1-r2000.tsv $(BINDIR)/contact
	@mkdir -p $(PLOTDIR)
	gap=$$($(BINDIR)/contact --flange-gap | tail -n 1); \
	$(GNUPLOT) -e "datadir='$(FIGDIR)'; out='$@.tmp'; fmt='$(FORMAT)'; gap=$${gap:-0.007}" \
	  scripts/style.gp $< && mv $@.tmp $@

# Paper Section 3 (Figs 5-6) and the ride-comfort summary: one run per Table 1
# case with the same irregularity through bin/simulate (issue 4), then psd and
# comfort on the car-body lateral acceleration above the front bogie.
SIM_CASES := case1-r2000 case2-r5000 case3-straight
PSD_OPTS  := --segment 20 --overlap 0.75
FIGURES   += $(PLOTDIR)/fig05_carbody_acc.$(FORMAT) $(PLOTDIR)/fig06_carbody_psd.$(FORMAT) \
             $(PLOTDIR)/comfort.$(FORMAT)
REPORTS   += $(FIGDIR)/carbody_bands.txt

$(FIGDIR)/sim_%.tsv: analyses/%.ini $(BINDIR)/simulate
	@mkdir -p $(@D)
	$(BINDIR)/simulate -p $< -o $@

$(FIGDIR)/psd_%.tsv: $(FIGDIR)/sim_%.tsv $(BINDIR)/psd
	$(BINDIR)/psd -i $< --column body1_ay $(PSD_OPTS) -o $@

$(FIGDIR)/comfort_%.tsv: $(FIGDIR)/sim_%.tsv $(BINDIR)/comfort
	$(BINDIR)/comfort -i $< --lateral body1_ay -o $@

$(FIGDIR)/comfort_summary.tsv: scripts/comfort_summary.sh $(SIM_CASES:%=$(FIGDIR)/comfort_%.tsv)
	sh $^ > $@.tmp && mv $@.tmp $@

# The band powers and the paper's statements about them (ok / not ok lines;
# a statement the model does not reproduce is reported, not hidden).
$(FIGDIR)/carbody_bands.txt: scripts/carbody_bands.sh $(BINDIR)/psd $(SIM_CASES:%=$(FIGDIR)/sim_%.tsv)
	PSD_OPTS='$(PSD_OPTS)' sh $< $(BINDIR) $(SIM_CASES:%=$(FIGDIR)/sim_%.tsv) > $@.tmp; \
	  rc=$$?; mv $@.tmp $@; cat $@; [ $$rc -le 1 ]

$(PLOTDIR)/fig05_carbody_acc.$(FORMAT): scripts/fig05_carbody_acc.gp scripts/style.gp $(SIM_CASES:%=$(FIGDIR)/sim_%.tsv)
	$(call plot,$<,$@)

$(PLOTDIR)/fig06_carbody_psd.$(FORMAT): scripts/fig06_carbody_psd.gp scripts/style.gp $(SIM_CASES:%=$(FIGDIR)/psd_%.tsv)
	$(call plot,$<,$@)

$(PLOTDIR)/comfort.$(FORMAT): scripts/comfort.gp scripts/style.gp $(FIGDIR)/comfort_summary.tsv
	$(call plot,$<,$@)

# Paper Section 4 (Figs 7-8): the cases without irregularity, the first
# wheelset's displacement along the track (20 samples/s is plenty for the
# plot) and the steady-curving displacement of every wheelset, normalised
# by the flange gap, outward positive.
FIGURES   += $(PLOTDIR)/fig07_ws1_no_irregularity.$(FORMAT) $(PLOTDIR)/fig08_steady_displacement.$(FORMAT)

$(FIGDIR)/noirr_%.tsv: analyses/%.ini $(BINDIR)/simulate
	@mkdir -p $(@D)
	$(BINDIR)/simulate -p $< -s irregularity.type=none -s output.rate_hz=20 -o $@

$(FIGDIR)/steady_%.tsv: analyses/%.ini $(BINDIR)/simulate
	@mkdir -p $(@D)
	$(BINDIR)/simulate -p $< --steady -o $@

$(PLOTDIR)/fig07_ws1_no_irregularity.$(FORMAT): scripts/fig07_ws1_no_irregularity.gp scripts/style.gp \
		$(SIM_CASES:%=$(FIGDIR)/noirr_%.tsv)
	@mkdir -p $(PLOTDIR)
	gap=$$(sed -n 's/^# flange gap \([0-9.e-]*\) m.*/\1/p' $(FIGDIR)/noirr_case1-r2000.tsv); \
	$(GNUPLOT) -e "datadir='$(FIGDIR)'; out='$@.tmp'; fmt='$(FORMAT)'; gap=$${gap:-0.007}" \
	  scripts/style.gp $< && mv $@.tmp $@

$(PLOTDIR)/fig08_steady_displacement.$(FORMAT): scripts/fig08_steady_displacement.gp scripts/style.gp \
		$(SIM_CASES:%=$(FIGDIR)/steady_%.tsv)
	$(call plot,$<,$@)

# Wheel-rail geometry: rolling-radius difference and contact angle against
# the wheelset's lateral displacement, conical 1/20 and S1002 on UIC60 1/40.
$(FIGDIR)/contact_conical.tsv: $(BINDIR)/contact
	@mkdir -p $(@D)
	$(BINDIR)/contact -o $@

$(FIGDIR)/contact_s1002.tsv: $(BINDIR)/contact
	@mkdir -p $(@D)
	$(BINDIR)/contact -s contact.wheel_profile=s1002 -o $@

$(PLOTDIR)/contact_geometry.$(FORMAT): scripts/contact_geometry.gp scripts/style.gp \
		$(FIGDIR)/contact_conical.tsv $(FIGDIR)/contact_s1002.tsv
	$(call plot,$<,$@)

# Equivalent conicity (EN 15302) against amplitude: both wheels, rails 1/40 and 1/20.
CONICITY_CASES := conical-1-20_1-40 conical-1-20_1-20 s1002_1-40 s1002_1-20
$(FIGDIR)/conicity_%.tsv: $(BINDIR)/contact
	@mkdir -p $(@D)
	w=$$(echo $* | sed 's/_.*//'); i=$$(echo $* | sed 's/.*_//; s/-/\//'); \
	$(BINDIR)/contact --conicity --amax 10 --namp 100 -s contact.wheel_profile=$$w \
	  -s contact.rail_inclination=$$i -o $@

$(PLOTDIR)/contact_conicity.$(FORMAT): scripts/contact_conicity.gp scripts/style.gp \
		$(CONICITY_CASES:%=$(FIGDIR)/conicity_%.tsv)
	$(call plot,$<,$@)

# Sine sweeps of the three cases (paper Section 5, Figs 9, 10, 12-15): one
# bin/sweep run per case, with the 1 and 2 Hz histories beside it.
SWEEP_CASES := case1-r2000 case2-r5000 case3-straight
SWEEP_TSV   := $(SWEEP_CASES:%=$(FIGDIR)/sweep_%.tsv)
FIGURES += $(PLOTDIR)/fig09_ws1_sine.$(FORMAT) $(PLOTDIR)/fig10_ws_transmissibility.$(FORMAT) \
           $(PLOTDIR)/fig13_sine_1hz.$(FORMAT) $(PLOTDIR)/fig14_phase.$(FORMAT) \
           $(PLOTDIR)/fig15_acc_transmissibility.$(FORMAT)

$(FIGDIR)/sweep_%.tsv: analyses/%.ini $(BINDIR)/sweep
	@mkdir -p $(FIGDIR)/hist_$*
	$(BINDIR)/sweep -p $< --save-histories $(FIGDIR)/hist_$* --history-freqs 1,2 -o $@

$(PLOTDIR)/fig09_ws1_sine.$(FORMAT): scripts/fig09_ws1_sine.gp scripts/style.gp $(SWEEP_TSV)
	$(call plot,$<,$@)
$(PLOTDIR)/fig10_ws_transmissibility.$(FORMAT): scripts/fig10_ws_transmissibility.gp scripts/style.gp $(SWEEP_TSV)
	$(call plot,$<,$@)
$(PLOTDIR)/fig13_sine_1hz.$(FORMAT): scripts/fig13_sine_1hz.gp scripts/style.gp $(SWEEP_TSV)
	$(call plot,$<,$@)
$(PLOTDIR)/fig14_phase.$(FORMAT): scripts/fig14_phase.gp scripts/style.gp $(SWEEP_TSV)
	$(call plot,$<,$@)
$(PLOTDIR)/fig15_acc_transmissibility.$(FORMAT): scripts/fig15_acc_transmissibility.gp scripts/style.gp $(SWEEP_TSV)
	$(call plot,$<,$@)

# Sweeps on flexible track (issue #16): Case 3 on the ballasted and the slab
# track with the contact coupling (a moving window, bin/sweep --help), and on
# the ballasted track stiffened 1e4 times (stiff: the rigid limit of
# tests/cli_sweep_flex.sh, so the contact mode's own physics is the same and
# the difference is the track's), against the rigid-track sweep above.
# FLEX_FREQS only: a frequency costs about 1 s (ballasted) to 1.6 s (slab)
# of CPU per simulated second, and the default 26 take some 300 simulated
# seconds; the full sweep is `make flexsweep-full`.
FLEX_FREQS  := 0.4,1,2,4,8
FLEX_TYPES  := ballasted slab stiff
FLEX_TRACK_ballasted := data/tracks/ballasted-zhai2004.ini
FLEX_TRACK_slab      := data/tracks/slab-crts1.ini
FLEX_TRACK_stiff     := data/tracks/ballasted-zhai2004.ini
FLEX_SETS_stiff := -p data/tracks/ballasted-stiffened-1e4.ini
FLEX_TSV    := $(FLEX_TYPES:%=$(FIGDIR)/flexsweep_%.tsv)
FIGURES     += $(PLOTDIR)/flex_transmissibility.$(FORMAT)

$(FIGDIR)/flexsweep_ballasted.tsv: analyses/case3-straight.ini $(FLEX_TRACK_ballasted) $(BINDIR)/sweep
	@mkdir -p $(@D)
	$(BINDIR)/sweep -p $< -p $(FLEX_TRACK_ballasted) -s structure.coupling=contact --freqs $(FLEX_FREQS) -o $@
$(FIGDIR)/flexsweep_slab.tsv: analyses/case3-straight.ini $(FLEX_TRACK_slab) $(BINDIR)/sweep
	@mkdir -p $(@D)
	$(BINDIR)/sweep -p $< -p $(FLEX_TRACK_slab) -s structure.coupling=contact --freqs $(FLEX_FREQS) -o $@
$(FIGDIR)/flexsweep_stiff.tsv: analyses/case3-straight.ini $(FLEX_TRACK_stiff) $(BINDIR)/sweep
	@mkdir -p $(@D)
	$(BINDIR)/sweep -p $< -p $(FLEX_TRACK_stiff) -s structure.coupling=contact $(FLEX_SETS_stiff) \
	  --freqs $(FLEX_FREQS) -o $@
$(FIGDIR)/flexsweep_full_%.tsv: analyses/case3-straight.ini $(BINDIR)/sweep
	@mkdir -p $(@D)
	$(BINDIR)/sweep -p $< -p $(FLEX_TRACK_$*) -s structure.coupling=contact $(FLEX_SETS_$*) -o $@

$(FIGDIR)/flexsweep_diff.tsv: scripts/flexsweep_diff.sh $(FLEX_TSV) $(FIGDIR)/sweep_case3-straight.tsv
	sh $< $(FIGDIR) > $@.tmp && mv $@.tmp $@

$(PLOTDIR)/flex_transmissibility.$(FORMAT): scripts/flex_transmissibility.gp scripts/style.gp \
		$(FLEX_TSV) $(FIGDIR)/sweep_case3-straight.tsv $(FIGDIR)/flexsweep_diff.tsv
	$(call plot,$<,$@)

.PHONY: flexsweep-full
flexsweep-full: $(FLEX_TYPES:%=$(FIGDIR)/flexsweep_full_%.tsv)

# Trains (issue 14): the five-car train of analyses/train5-hs.ini on the three
# Table 1 cases, every car measured; car 1 and the middle car 3 against one car
# alone (the SWEEP_TSV above), as a figure and the README table.
TRAIN_TSV := $(SWEEP_CASES:%=$(FIGDIR)/train5_%.tsv)
FIGURES   += $(PLOTDIR)/train5_transmissibility.$(FORMAT)
REPORTS   += $(FIGDIR)/train5_table.md

$(FIGDIR)/train5_%.tsv: analyses/%.ini analyses/train5-hs.ini $(BINDIR)/sweep
	@mkdir -p $(@D)
	$(BINDIR)/sweep -p $< -p analyses/train5-hs.ini --car 3 -o $@

$(PLOTDIR)/train5_transmissibility.$(FORMAT): scripts/train5.gp scripts/style.gp $(TRAIN_TSV) $(SWEEP_TSV)
	$(call plot,$<,$@)

$(FIGDIR)/train5_table.md: scripts/train5_table.sh $(TRAIN_TSV) $(SWEEP_TSV)
	sh $< $(FIGDIR) > $@.tmp && mv $@.tmp $@ && cat $@

# The inter-car yaw damper and the train's body-yaw mode (README table
# results:yawdamp): five default cars, simulate --hunting at each cyaw; its yaw_*
# columns are the oscillatory mode with the largest car-body yaw share.
YAWDAMP_C := 0 1e5 3e5 1e6
REPORTS   += $(FIGDIR)/train_yawdamp.tsv
$(FIGDIR)/train_yawdamp.tsv: $(BINDIR)/simulate
	@mkdir -p $(@D)
	printf 'cyaw\tyaw_freq_hz\tyaw_damping\tyaw_share\n' > $@.tmp
	for c in $(YAWDAMP_C); do \
	  $(BINDIR)/simulate -s train.cars=5 -s intercar.cyaw=$$c --hunting | \
	    awk -F'\t' -v c=$$c '/^#/ { next } !h++ { for (i = 1; i <= NF; i++) k[$$i] = i; next } \
	      NR > 0 && !done++ { printf "%s\t%.10g\t%s\t%s\n", c, $$k["yaw_im"] / (2 * 3.14159265358979), $$k["yaw_damping"], $$k["yaw_share"] }' >> $@.tmp || exit 1; \
	done
	mv $@.tmp $@

# Design studies beyond the paper: every folder analyses/study-<name>/ is one
# (found, not listed).  A folder with study.ini is that bin/study definition
# (scripts/make_studies.sh writes the shipped radius, cant and speed ones); a
# folder of case files only is the study of those files (--case-file each).
# Each is swept at STUDY_FREQS (bin/study --run sweep, cases in
# build/fig/studies.cases/, shared by all studies so that a case two studies
# hold is computed once, resumable) into build/fig/study-<name>.tsv and
# drawn as plots/study_<name>.png, one curve per case, labelled by the keys
# that differ between the cases and ordered by their values.
STUDY_FREQS ?= 0.4,0.6,0.8,1,1.2,1.6,2,3,4,6,8
STUDY_JOBS  ?= 2
STUDIES     := $(patsubst analyses/study-%/,%,$(sort $(dir $(wildcard analyses/study-*/*.ini))))
study_def    = $(wildcard analyses/study-$(1)/study.ini)
study_args   = $(if $(call study_def,$(1)),--study $(call study_def,$(1)),\
                 $(foreach f,$(sort $(wildcard analyses/study-$(1)/*.ini)),--case-file $(f)))
study_title  = $(or $(shell sed -n 's/^title *= *//p' analyses/study-$(1)/study.ini 2>/dev/null),Study $(1))

define study_rule
FIGURES += $(PLOTDIR)/study_$(1).$(FORMAT)
$(FIGDIR)/study-$(1).tsv: $(wildcard analyses/study-$(1)/*.ini) $(BINDIR)/study $(BINDIR)/sweep
	@mkdir -p $(FIGDIR)
	$(BINDIR)/study $(call study_args,$(1)) --run sweep --freqs $(STUDY_FREQS) -j $(STUDY_JOBS) \
	  --quiet --dir $(FIGDIR)/studies.cases -o $$@
$(PLOTDIR)/study_$(1).$(FORMAT): scripts/study.gp scripts/style.gp scripts/study_labels.sh $(FIGDIR)/study-$(1).tsv
	@mkdir -p $(PLOTDIR)
	sh scripts/study_labels.sh $(FIGDIR)/study-$(1).tsv > $(FIGDIR)/study-$(1).labels
	$(GNUPLOT) -e "datadir='$(FIGDIR)'; out='$$@.tmp'; fmt='$(FORMAT)'; \
	  file='$(FIGDIR)/study-$(1).tsv'; cases='$$$$(sed -n 1p $(FIGDIR)/study-$(1).labels)'; \
	  labels='$$$$(sed -n 2p $(FIGDIR)/study-$(1).labels)'; \
	  what='$(call study_title,$(1))'" scripts/style.gp $$< && mv $$@.tmp $$@
endef
$(foreach s,$(STUDIES),$(eval $(call study_rule,$(s))))

# ---- flexible track (issue #15, trackdyn) ------------------------------------------
# Receptance of both track types, static deflection against the Winkler beam,
# and the Wilson-theta accuracy chart.  Parameters: data/tracks/*.ini.
TRACK_SETS := ballasted-zhai2004 slab-crts1
FIGURES += $(PLOTDIR)/track_receptance.$(FORMAT) $(PLOTDIR)/track_static.$(FORMAT) \
           $(PLOTDIR)/track_wilson.$(FORMAT)

$(FIGDIR)/trackdyn_recept_%_node.tsv: data/tracks/%.ini $(BINDIR)/trackdyn
	@mkdir -p $(@D)
	$(BINDIR)/trackdyn -p $< --receptance --at node --nf 400 -o $@

$(FIGDIR)/trackdyn_recept_%_mid.tsv: data/tracks/%.ini $(BINDIR)/trackdyn
	@mkdir -p $(@D)
	$(BINDIR)/trackdyn -p $< --receptance --at mid-span --nf 400 -o $@

$(FIGDIR)/trackdyn_recept_%_lat.tsv: data/tracks/%.ini $(BINDIR)/trackdyn
	@mkdir -p $(@D)
	$(BINDIR)/trackdyn -p $< --receptance --dir lateral --nf 400 -o $@

$(FIGDIR)/trackdyn_static_%.tsv: data/tracks/%.ini $(BINDIR)/trackdyn
	@mkdir -p $(@D)
	$(BINDIR)/trackdyn -p $< --static --load x=30,P=7e4 -o $@

$(FIGDIR)/trackdyn_static_mid_%.tsv: data/tracks/%.ini $(BINDIR)/trackdyn
	@mkdir -p $(@D)
	$(BINDIR)/trackdyn -p $< --static --load x=30.3,P=7e4 -o $@

$(FIGDIR)/trackdyn_accuracy_%.tsv: $(BINDIR)/trackdyn
	@mkdir -p $(@D)
	$(BINDIR)/trackdyn --accuracy -s integrator.second_order=$* -o $@

$(PLOTDIR)/track_receptance.$(FORMAT): scripts/track_receptance.gp scripts/style.gp \
		$(foreach t,$(TRACK_SETS),$(FIGDIR)/trackdyn_recept_$(t)_node.tsv $(FIGDIR)/trackdyn_recept_$(t)_mid.tsv \
		$(FIGDIR)/trackdyn_recept_$(t)_lat.tsv)
	$(call plot,$<,$@)

# The Winkler curve from the keys in the table's header (pad and ballast in series).
$(PLOTDIR)/track_static.$(FORMAT): scripts/track_static.gp scripts/style.gp \
		$(FIGDIR)/trackdyn_static_ballasted-zhai2004.tsv $(FIGDIR)/trackdyn_static_mid_ballasted-zhai2004.tsv
	@mkdir -p $(PLOTDIR)
	keys=$$(awk -F' = ' '/^# structure\.(pad_kv|ballast_kv|support_spacing|rail_E|rail_Iv) =/ \
	  { sub("# structure.", "", $$1); printf "%s=%s; ", $$1, $$2 }' $(FIGDIR)/trackdyn_static_ballasted-zhai2004.tsv); \
	$(GNUPLOT) -e "datadir='$(FIGDIR)'; out='$@.tmp'; fmt='$(FORMAT)'; $$keys" scripts/style.gp $< && mv $@.tmp $@

$(PLOTDIR)/track_wilson.$(FORMAT): scripts/track_wilson.gp scripts/style.gp \
		$(FIGDIR)/trackdyn_accuracy_wilson.tsv $(FIGDIR)/trackdyn_accuracy_newmark.tsv \
		$(FIGDIR)/trackdyn_accuracy_hht.tsv
	$(call plot,$<,$@)

# The design example (README "Design studies"): the yaw-damper coefficient and
# the secondary lateral stiffness that minimise the car-body N_MV of case 2
# (simulate + comfort on body1_ay) with the linear critical speed (simulate
# --hunting) at least 1.1 x 1.2 x 230 = 303.6 km/h.  The yaw damper is searched
# over 1e4-3e6 N s/m per side (README: why), the stiffness over 8e4-4e5 N/m.
# An 11 x 13 grid for the contour map (143 cases, README: cost), then GSL's
# Nelder-Mead from the default vehicle and from the grid's best case, and a
# line along yaw_damper.c (1e3-1e8, beyond the bounds) through the optimum;
# every case cached in build/fig/design_yawdamper.cases/ (a rerun computes
# nothing).
DESIGN_BASE := analyses/case2-r5000.ini
DESIGN_VLIM := 303.6
DESIGN_C    := 1e4:3e6
DESIGN_KY   := 8e4:4e5
DESIGN_OVER := --over yaw_damper.c=$(DESIGN_C):log --over secondary.ky=$(DESIGN_KY):log
DESIGN_MIN  := --minimize nmv $(DESIGN_OVER) --subject-to 'critical_speed_kmh>=$(DESIGN_VLIM)' \
               --run comfort,hunting --max-evals 100 --tol 1e-2 --quiet --dir $(FIGDIR)/design_yawdamper.cases
DESIGN_DEPS := $(DESIGN_BASE) $(BINDIR)/study $(BINDIR)/simulate $(BINDIR)/comfort scripts/figures.mk
FIGURES += $(PLOTDIR)/design_yawdamper.$(FORMAT) $(PLOTDIR)/design_sensitivity.$(FORMAT)
REPORTS += $(FIGDIR)/design_optimum.tsv $(FIGDIR)/design_cscan.tsv

$(FIGDIR)/design_grid.tsv: $(DESIGN_DEPS)
	@mkdir -p $(FIGDIR)
	$(BINDIR)/study -p $(DESIGN_BASE) --vary yaw_damper.c=$(DESIGN_C):11:log --vary secondary.ky=$(DESIGN_KY):13:log \
	  --run comfort,hunting -j $(STUDY_JOBS) --quiet --dir $(FIGDIR)/design_yawdamper.cases -o $@

$(FIGDIR)/design_path.tsv: $(DESIGN_DEPS)
	@mkdir -p $(FIGDIR)
	$(BINDIR)/study -p $(DESIGN_BASE) $(DESIGN_MIN) -o $@

# started at the grid's best feasible case (-s sets the start)
$(FIGDIR)/design_path_best.tsv: $(FIGDIR)/design_grid.tsv scripts/design_summary.sh $(DESIGN_DEPS)
	$(BINDIR)/study -p $(DESIGN_BASE) $$(sh scripts/design_summary.sh --start $< $(DESIGN_VLIM)) $(DESIGN_MIN) -o $@

$(FIGDIR)/design_optimum.tsv: scripts/design_summary.sh $(FIGDIR)/design_grid.tsv $(FIGDIR)/design_path.tsv \
		$(FIGDIR)/design_path_best.tsv
	sh $< $(FIGDIR) $(DESIGN_VLIM) > $@.tmp && mv $@.tmp $@ && cat $@

# N_MV and v_crit along the yaw-damper coefficient, beyond the search's bounds,
# at the optimum's secondary.ky: is the optimum's yaw_damper.c on a bound because N_MV is
# monotonic there?
$(FIGDIR)/design_cscan.tsv: $(FIGDIR)/design_optimum.tsv $(DESIGN_DEPS)
	$(BINDIR)/study -p $(DESIGN_BASE) $$(awk -F'\t' '$$1 == "optimum" { print "-s secondary.ky=" $$3 }' $<) \
	  --vary yaw_damper.c=1e3:1e8:21:log --run comfort,hunting -j $(STUDY_JOBS) --quiet \
	  --dir $(FIGDIR)/design_yawdamper.cases -o $@

$(FIGDIR)/design_grid_map.tsv: scripts/design_map.awk $(FIGDIR)/design_grid.tsv
	awk -f $^ > $@.tmp && mv $@.tmp $@

$(PLOTDIR)/design_yawdamper.$(FORMAT): scripts/design_yawdamper.gp scripts/style.gp $(FIGDIR)/design_grid_map.tsv \
		$(FIGDIR)/design_path.tsv $(FIGDIR)/design_path_best.tsv $(FIGDIR)/design_optimum.tsv
	@mkdir -p $(PLOTDIR)
	$(GNUPLOT) -e "datadir='$(FIGDIR)'; out='$@.tmp'; fmt='$(FORMAT)'; vlim=$(DESIGN_VLIM)" scripts/style.gp $< && mv $@.tmp $@

$(FIGDIR)/design_sensitivity.tsv: $(DESIGN_DEPS)
	@mkdir -p $(FIGDIR)
	$(BINDIR)/study -p $(DESIGN_BASE) --sensitivity yaw_damper.c,secondary.ky,secondary.cy,primary.ky \
	  --step 0.05 --run comfort,hunting -j $(STUDY_JOBS) --quiet --dir $(FIGDIR)/design_yawdamper.cases -o $@

$(FIGDIR)/design_sensitivity_bars.tsv: $(FIGDIR)/design_sensitivity.tsv
	awk -F'\t' 'BEGIN { print "key\tmetric\telasticity\tcolour" } /^#/ || $$1 == "rank" { next } $$3 == "nmv" { c = 1 } $$3 == "wz_lateral" { c = 2 } \
	  $$3 == "critical_speed_kmh" { c = 3 } c { print $$2 "\t" $$3 "\t" $$NF "\t" c; c = 0 }' $< > $@.tmp && mv $@.tmp $@

$(PLOTDIR)/design_sensitivity.$(FORMAT): scripts/design_sensitivity.gp scripts/style.gp \
		$(FIGDIR)/design_sensitivity_bars.tsv
	$(call plot,$<,$@)

# Every figure, and the reports beside them (e.g. the paper's band
# statements checked on the model).  Kept last: prerequisites are expanded
# when a rule is read, so the lists must be complete here.
# Set-up results (contact tables) are shared by every program run through
# the cache (src/lib/core/ld_cache.h); `make clean` removes it with build/.
# Seed cases of issue #16 (their own file, to keep this one small).
include scripts/seeds.mk
# One car in flange contact on the flexible track (structure.coupling = contact).
include scripts/contact.mk

figures bench: export LATDYN_CACHE_DIR ?= $(abspath build/cache)
# The longest sequential chains first (the design example's Nelder-Mead path,
# the five-car sweeps), so that `make -j` does not leave them for last.
figures: deps-check $(FIGDIR)/design_path.tsv $(TRAIN_TSV) $(FIGURES) $(REPORTS)

# Lists what `make figures` produces.
list-figures:
	@printf '%s\n' $(FIGURES) $(REPORTS)
.PHONY: list-figures
