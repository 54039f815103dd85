# Kubernetes: a gen-data run as an Indexed Job (one pod per shard, the shard index from
# JOB_COMPLETION_INDEX), then a merge-data Job. Shards go to a shared volume; each pod writes
# only its own shard (complete or absent), so a retried pod resumes cleanly.
#
#   kubectl apply -f scripts/cluster/gen-data-k8s.yaml
#   kubectl wait --for=condition=complete job/shelfplan-gen-data --timeout=24h
#   kubectl apply -f scripts/cluster/merge-data-k8s.yaml   # Kubernetes has no job dependencies
#
# Set the image (a build of this repository with build/bin/shelfplan at /opt/shelfplan), the
# volume claim and the run (SCENES, SEED, K = completions) for your cluster. Not tested here:
# this machine has no Kubernetes; the Slurm path is tested for real (test-slurm-local.sh).
apiVersion: batch/v1
kind: Job
metadata:
  name: shelfplan-gen-data
spec:
  completionMode: Indexed
  completions: 16          # K: the number of shards
  parallelism: 8
  backoffLimitPerIndex: 2  # Kubernetes >= 1.28; older clusters: use backoffLimit
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: gen-data
          image: shelfplan:latest
          resources:
            requests: {cpu: "1", memory: "1Gi"}
          env:
            - {name: SCENES, value: "1000"}
            - {name: SEED, value: "1"}
            - {name: SHARDS, value: "16"}   # = completions
            - {name: PER_SCENE, value: "20"}
          command: ["/bin/sh", "-c"]
          args:
            - >-
              exec /opt/shelfplan/build/bin/shelfplan gen-data --quiet --out /data/train
              --scenes "$SCENES" --seed "$SEED" --shard "$JOB_COMPLETION_INDEX/$SHARDS"
              --per-scene "$PER_SCENE"
          volumeMounts:
            - {name: data, mountPath: /data}
      volumes:
        - name: data
          persistentVolumeClaim: {claimName: shelfplan-data}
