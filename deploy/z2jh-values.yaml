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
  # Per student: one server and one kernel. Starting values with headroom: measure what a
  # student costs on your nodes before a large class.
  memory:
    guarantee: 512M
    limit: 1G
  cpu:
    guarantee: 0.05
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
