"""The Sizer-style benchmark: data, baselines, metrics and the report of `smplicit-fit bench`."""
