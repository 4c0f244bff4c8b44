# reports: the plotting module (plot/), figure definitions and the HTML figure report.
add_subdirectory(plot)
