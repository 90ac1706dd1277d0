# Integration tests start real processes talking DDS on this machine (localhost profile).
