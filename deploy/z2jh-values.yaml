# zero-to-jupyterhub values for a class too large for one machine (helm chart "jupyterhub").
# NOT run by the course's tests (they run deploy/jupyterhub_config.py on one machine):
# check it on your cluster. Replace what is <in angle brackets>.
hub:
  config:
    Authenticator:
      admin_users: [<teacher>]
    # A real authenticator: the university's OAuth/OIDC or LDAP (oauthenticator, ldapauthenticator).
    JupyterHub:
      authenticator_class: <generic-oauth>
singleuser:
  # An image with the environment of deploy/single_user_env.sh: deploy/requirements.txt and
  # the course's package, Formgrader and Create Assignment turned off for the students.
  image:
    name: <registry>/ccd-course-singleuser
    tag: <tag>
  defaultUrl: /lab
  # Per student: one server and one kernel. Measured on 2026-12-21 by
  # `python -m benchmarks.class_capacity` (8 students on notebook 03, one viewing its live
  # scene; a shared 2-core machine, load average 5 to 14): 270 MB resident per student
  # (server 150 MB + kernel 120 MB); 26 to 56 % of a core while the student holds the arrow
  # keys on the scene (seven runs: it moves with the load), 0.35 to 0.55 % resting
  # with the page open (the view's heartbeat every 5 s), 0.02 % unseen.
  # guarantee = that memory + 64 MB, rounded up; limit = twice it (a second notebook's
  # kernel, the student's own arrays). CPU guarantee = the playing share + 0.05, rounded up,
  # from the run that measured 50 % (load 8.1; three runs at load 5 to 14 printed 0.35 to 0.45):
  # every student of a practical session may drive the scene at once; limit = one core.
  # A 16-core, 64 GB node then holds 24 students (its memory alone would hold 153).
  memory:
    guarantee: 384M
    limit: 768M
  cpu:
    guarantee: 0.6
    limit: 1
  storage:
    extraVolumes:
      # nbgrader's exchange, shared by every user's pod: a ReadWriteMany claim (NFS, CephFS,
      # a cloud file share). Without a shared disk, use ngshare instead (an nbgrader exchange
      # served by a hub service).
      - name: nbgrader-exchange
        persistentVolumeClaim:
          claimName: nbgrader-exchange
    extraVolumeMounts:
      - name: nbgrader-exchange
        mountPath: /usr/local/share/nbgrader/exchange
