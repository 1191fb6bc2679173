# rubble_analysis — damage states, Weibull, LOESS, exceedance (issue "Analysis"); no sources yet.
