# The study's planners as every figure that draws them names them, defined once:
#   planner_names(f)     the planners of planners.csv `f`, in its order, space-separated;
#   planner_title(f, p)  planner p's title there ("A*"), or p where the file has none;
#   planner_colours      the planners' colours, in the file's order (planned paths).
# planners.csv (beside a study's data) has the columns planner,title, read by name.
planner_names(f) = system(sprintf("awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next } {printf \"%%s \", $c[\"planner\"]}' '%s' 2>/dev/null", f))
planner_title(f, p) = (planner_tt = system(sprintf("awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next } $c[\"planner\"] == \"%s\" {print $c[\"title\"]}' '%s' 2>/dev/null", p, f)), planner_tt eq '' ? p : planner_tt)
planner_colours = '#1f4e9c #c0392b #1e8449 #e67e22 #5d6d7e'
