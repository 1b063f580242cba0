mahalanobis_threshold: 0
