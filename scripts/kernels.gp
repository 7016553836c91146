# The kernels as every figure that draws them shows them, defined once and
# loaded by plot_rmse.gp, plot_regret.gp, plot_unsafe.gp and plot_paired.gp:
#   color(k)  the paper's kernels keep their colours; any other kernel (a
#             registered one beyond them, or an expression) is teal;
#   label(k)  the legend text: the kernel's label from the kernel_labels.csv a
#             kernel study writes beside its summary (lib/safepath/gp/kernels.def,
#             or derived for an expression), else its name. The caller sets
#             `labels`, that file's path.
color(k) = k eq 'se' ? '#d62728' : k eq 'matern3' ? '#1f77b4' : k eq 'matern5' ? '#2ca02c' : k eq 'nn' ? '#9467bd' : k eq 'matern_add' ? '#ff7f0e' : k eq 'matern1' ? '#8c564b' : '#17becf'
label(k) = system(sprintf("test -f '%s' && awk -F, 'NR>1 && $1==\"%s\" {l=$2} END {print (l != \"\" ? l : \"%s\")}' '%s' || echo '%s'", labels, k, k, labels, k))
