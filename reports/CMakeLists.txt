# reports/: the design-review PDF and its plotting layer (issue 6).
# Reads files only (CSV, JSON, PNG, snapshots through rc_snapshot's reader):
# never links rc_engine or rc_render. Text through pango; every PDF is
# rewritten by libqpdf (rp_pdf.c).
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo cairo-pdf cairo-svg cairo-png pangocairo)
pkg_check_modules(QPDF REQUIRED IMPORTED_TARGET libqpdf)
add_library(rc_reports STATIC
  rp_util.c rp_json.c rp_ticks.c rp_style.c rp_text.c rp_legend.c rp_axes.c rp_lines.c
  rp_heat.c rp_axes3d.c rp_fig.c rp_pdf.c rp_doc.c rp_run.c rp_pub.c rp_report.c rp_paper.c)
rc_public_headers(rc_reports rp_report.h rp_plot.h rp_doc.h rp_json.h rp_csv.h rp_util.h)
target_compile_options(rc_reports PRIVATE ${RC_WARNINGS})
target_link_libraries(rc_reports PUBLIC rc_snapshot rc_base PkgConfig::CAIRO PkgConfig::QPDF m)
