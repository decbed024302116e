# Stage: virtual_point (rules are added by the issue that builds this stage).
